// Top-level fields of one JSON object line, taken or added without parsing
// the values: ricepublish adds "stream_id" and "line" to a batch line and
// takes its "health" object as it was written (docs/mill.md, "Topics").
#pragma once

#include <optional>
#include <string>

namespace rice {

// The text of the value under key at the top level of the object (an
// object, array, string with its quotes, number, true/false/null), or
// nothing when the key is absent. Strings and nesting are respected, so a
// key inside a nested object or a string is not found. Throws
// std::invalid_argument when the line is not one JSON object.
std::optional<std::string> json_top_level_value(const std::string& object_line, const std::string& key);

// The object with the fields of prefix_object (itself an object line such as
// JsonLineWriter makes) placed before its own fields. Throws
// std::invalid_argument when either is not an object.
std::string json_prepend_fields(const std::string& object_line, const std::string& prefix_object);

}  // namespace rice
