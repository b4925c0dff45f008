// The reports as JSON Lines: one flat object per line.
#pragma once

#include <string>

#include "report_fields.h"

namespace rice {

// One JSON object, without a trailing newline.
std::string to_json_line(const ReportFields& fields);

inline std::string batch_report_to_json(const BatchReport& r) { return to_json_line(batch_report_fields(r)); }
inline std::string object_record_to_json(const ObjectRecord& o) { return to_json_line(object_record_fields(o)); }

}  // namespace rice
