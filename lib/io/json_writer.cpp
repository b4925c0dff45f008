#include "json_writer.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace rice {

std::string json_quote(const char* s) {
  std::string out = "\"";
  for (const char* p = s; *p; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
  return out;
}

std::string json_array(const std::vector<double>& values, int significant_digits) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    if (!std::isfinite(values[i])) {
      out += "null";
    } else {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.*g", significant_digits, values[i]);
      out += buf;
    }
  }
  return out + "]";
}

std::string json_array(const std::vector<uint64_t>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(values[i]);
  }
  return out + "]";
}

void JsonLineWriter::key(const char* name) {
  if (!first_) body_ += ',';
  first_ = false;
  body_ += json_quote(name);
  body_ += ':';
}

JsonLineWriter& JsonLineWriter::field(const char* name, double value, int significant_digits) {
  key(name);
  if (!std::isfinite(value)) {
    body_ += "null";
  } else {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", significant_digits, value);
    body_ += buf;
  }
  return *this;
}

JsonLineWriter& JsonLineWriter::field(const char* name, int64_t value) {
  key(name);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%" PRId64, value);
  body_ += buf;
  return *this;
}

JsonLineWriter& JsonLineWriter::field(const char* name, uint64_t value) {
  key(name);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%" PRIu64, value);
  body_ += buf;
  return *this;
}

JsonLineWriter& JsonLineWriter::field(const char* name, bool value) {
  key(name);
  body_ += value ? "true" : "false";
  return *this;
}

JsonLineWriter& JsonLineWriter::field(const char* name, const char* value) {
  key(name);
  body_ += value ? json_quote(value) : "null";
  return *this;
}

JsonLineWriter& JsonLineWriter::null_field(const char* name) {
  key(name);
  body_ += "null";
  return *this;
}

JsonLineWriter& JsonLineWriter::raw_field(const char* name, const std::string& encoded_json) {
  key(name);
  body_ += encoded_json;
  return *this;
}

}  // namespace rice
