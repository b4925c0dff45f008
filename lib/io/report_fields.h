// The fields of the reports as a neutral list of named values, so that the
// JSON line, the CSV row and the GStreamer bus message are all built from one
// definition and never disagree (field names: docs/reports.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../core/object.h"
#include "../stats/batch_stats.h"

namespace rice {

struct ReportValue {
  enum class Kind { null, boolean, integer, unsigned_integer, real, string, real_array, unsigned_array, warnings,
                    json };
  Kind kind = Kind::null;
  bool boolean = false;
  int64_t integer = 0;
  uint64_t unsigned_integer = 0;
  double real = 0.0;  // NaN and infinities are stored as null
  std::string string;
  std::vector<double> reals;         // real_array; NaN entries are written as null
  std::vector<uint64_t> unsigneds;   // unsigned_array
  std::vector<BatchWarning> warnings;  // warnings: JSON objects {code, message}; in CSV the codes, ';'-separated
  // json: an encoded JSON value in `string`, written as it is in a JSON line,
  // as text in a CSV cell and as a string on the bus.

  static ReportValue null_value() { return {}; }
  static ReportValue of(bool v);
  static ReportValue of(int64_t v);
  static ReportValue of(uint64_t v);
  static ReportValue of(double v);  // null if not finite
  static ReportValue of(const char* v);  // null if nullptr
  static ReportValue timestamp_ns(int64_t v);  // null if negative (unknown)
  static ReportValue of(const std::vector<double>& v);
  static ReportValue of(const std::vector<uint64_t>& v);
  static ReportValue of(const std::vector<BatchWarning>& v);
  static ReportValue of(const std::string& v) { return of(v.c_str()); }
  static ReportValue json(const std::string& encoded);
  static ReportValue text_or_null(const std::string& v) { return v.empty() ? null_value() : of(v); }
};

struct ReportField {
  const char* name;
  ReportValue value;
};

using ReportFields = std::vector<ReportField>;

// What the object line says about one object of one frame.
struct ObjectRecord {
  uint64_t frame = 0;     // 0-based index of the buffer in the stream
  int64_t pts_ns = -1;    // -1: no timestamp (written as null)
  uint32_t id = 0;        // index of the object within its frame
  double x = 0.0;         // centroid, image pixels
  double y = 0.0;
  ObjectStatus status = ObjectStatus::unknown;
  double length_mm = not_measured();
  double width_mm = not_measured();
  double area_mm2 = not_measured();
  GrainClass grain_class = GrainClass::unknown;
  double p_broken = not_measured();
};

ReportFields batch_report_fields(const BatchReport& report);
ReportFields object_record_fields(const ObjectRecord& record);

}  // namespace rice
