// An identifier for one run of a publisher, so that a consumer can tell the
// batches of one run from another's and drop a batch it already has by
// (stream_id, batch): a random UUID (RFC 4122 version 4) as text.
#pragma once

#include <string>

namespace rice {

// 36 characters: 8-4-4-4-12 lower-case hexadecimal digits, version 4.
std::string make_stream_id();

}  // namespace rice
