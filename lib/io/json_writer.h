// A minimal writer for one flat JSON object per line (JSON Lines). Numbers
// that are NaN or infinite are written as null, since JSON has no NaN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rice {

class JsonLineWriter {
 public:
  JsonLineWriter& field(const char* name, double value, int significant_digits = 6);
  JsonLineWriter& field(const char* name, int64_t value);
  JsonLineWriter& field(const char* name, uint64_t value);
  JsonLineWriter& field(const char* name, int value) { return field(name, static_cast<int64_t>(value)); }
  JsonLineWriter& field(const char* name, bool value);
  JsonLineWriter& field(const char* name, const char* value);  // nullptr writes null
  JsonLineWriter& field(const char* name, const std::string& value) { return field(name, value.c_str()); }
  JsonLineWriter& null_field(const char* name);
  // Inserts an already-encoded JSON value (array or object) verbatim.
  JsonLineWriter& raw_field(const char* name, const std::string& encoded_json);

  // The object, without a trailing newline.
  std::string str() const { return body_ + "}"; }

 private:
  void key(const char* name);
  std::string body_ = "{";
  bool first_ = true;
};

// Encodes s as a JSON string literal, with quotes.
std::string json_quote(const char* s);

// JSON arrays of numbers; NaN or infinite values are written as null.
std::string json_array(const std::vector<double>& values, int significant_digits = 7);
std::string json_array(const std::vector<uint64_t>& values);

}  // namespace rice
