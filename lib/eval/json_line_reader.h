// Reads one flat JSON object (as the report lines are): values that are
// numbers, strings, true/false, null, arrays of numbers/nulls, or arrays of
// flat objects of strings and numbers (the batch line's warnings); a nested
// object (the batch line's health) is kept as its JSON text.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rice {

struct JsonValue {
  enum class Kind { null, number, string, boolean, number_array, object_array, object };
  Kind kind = Kind::null;
  double number = 0.0;
  std::string string;  // string; object: the object's JSON text
  bool boolean = false;
  std::vector<double> numbers;  // null entries are NaN
  // object_array: each object's values as text (a number as written).
  std::vector<std::map<std::string, std::string>> objects;
};

using JsonObject = std::map<std::string, JsonValue>;

// Throws std::invalid_argument with the position of the problem.
JsonObject parse_json_line(const std::string& line);

// The number under key, or NaN when absent or not a number.
double json_number(const JsonObject& object, const std::string& key);

}  // namespace rice
