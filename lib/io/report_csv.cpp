#include "report_csv.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace rice {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

// RFC 4180: quote a cell holding a comma, a quote or a line break.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string value_text(const ReportValue& v) {
  switch (v.kind) {
    case ReportValue::Kind::null: return "";
    case ReportValue::Kind::boolean: return v.boolean ? "true" : "false";
    case ReportValue::Kind::integer: return std::to_string(v.integer);
    case ReportValue::Kind::unsigned_integer: return std::to_string(v.unsigned_integer);
    case ReportValue::Kind::real: return number(v.real);
    case ReportValue::Kind::string:
    case ReportValue::Kind::json: return v.string;
    case ReportValue::Kind::real_array: {
      std::string out;
      for (size_t i = 0; i < v.reals.size(); ++i) out += (i ? ";" : "") + number(v.reals[i]);
      return out;
    }
    case ReportValue::Kind::unsigned_array: {
      std::string out;
      for (size_t i = 0; i < v.unsigneds.size(); ++i) out += (i ? ";" : "") + std::to_string(v.unsigneds[i]);
      return out;
    }
    case ReportValue::Kind::warnings: {
      std::string out;
      for (size_t i = 0; i < v.warnings.size(); ++i) out += (i ? ";" : "") + v.warnings[i].code;
      return out;
    }
  }
  return "";
}

}  // namespace

std::string csv_header(const ReportFields& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + cell(fields[i].name);
  return out;
}

std::string csv_row(const ReportFields& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + cell(value_text(fields[i].value));
  return out;
}

}  // namespace rice
