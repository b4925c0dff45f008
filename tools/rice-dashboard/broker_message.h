// Decoding what ricepublish puts on the broker, with clear refusals: a batch
// line (JSON object with an integer "batch"), a health object, a status text,
// a JPEG snapshot. JSON is parsed with json-glib and re-encoded, so what the
// dashboard passes on is always one line of strict JSON.
#pragma once

#include <cstddef>
#include <string>

#include "line_state.h"

namespace rice_dashboard {

constexpr size_t kMaxJsonBytes = 1 << 20;     // a batch line is a few kB
constexpr size_t kMaxStatusBytes = 64;        // "online" / "offline"
constexpr size_t kMaxImageBytes = 16u << 20;  // a JPEG of one frame

// Throws std::invalid_argument saying what is wrong: not JSON, not an
// object, no integer "batch", a number out of range, too long.
BatchMessage decode_batch(const std::string& payload);

// Any JSON object, re-encoded on one line, with its "stream_id" and "batch"
// (as ricepublish puts first) when it has them; throws std::invalid_argument
// for what is not one object, or a "stream_id" or "batch" of another type.
HealthMessage decode_health(const std::string& payload);

// The status text with surrounding white space removed; throws
// std::invalid_argument for text that is too long, not UTF-8 or holds
// control characters.
std::string decode_status(const std::string& payload);

// Throws std::invalid_argument unless payload starts like a JPEG (FF D8 FF)
// and is at most kMaxImageBytes.
void check_jpeg(const std::string& payload);

}  // namespace rice_dashboard
