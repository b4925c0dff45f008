#include "io/json_object_fields.h"

#include <stdexcept>

namespace rice {

namespace {

size_t skip_space(const std::string& s, size_t i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  return i;
}

std::invalid_argument bad(const std::string& what, size_t at) {
  return std::invalid_argument("Not a JSON object line: " + what + " at character " + std::to_string(at));
}

// The end (one past) of the string starting with the quote at i.
size_t string_end(const std::string& s, size_t i) {
  for (size_t j = i + 1; j < s.size(); ++j) {
    if (s[j] == '\\')
      ++j;
    else if (s[j] == '"')
      return j + 1;
  }
  throw bad("an unterminated string", i);
}

// The end (one past) of the value starting at i: a string, a nested object or
// array (brackets counted outside strings), or a bare word or number.
size_t value_end(const std::string& s, size_t i) {
  if (i >= s.size()) throw bad("a missing value", i);
  if (s[i] == '"') return string_end(s, i);
  if (s[i] == '{' || s[i] == '[') {
    int depth = 0;
    for (size_t j = i; j < s.size(); ++j) {
      if (s[j] == '"') {
        j = string_end(s, j) - 1;
      } else if (s[j] == '{' || s[j] == '[') {
        ++depth;
      } else if (s[j] == '}' || s[j] == ']') {
        if (--depth == 0) return j + 1;
      }
    }
    throw bad("an unclosed object or array", i);
  }
  size_t j = i;
  while (j < s.size() && s[j] != ',' && s[j] != '}' && s[j] != ' ' && s[j] != '\t') ++j;
  if (j == i) throw bad("a missing value", i);
  return j;
}

// Index just after the opening brace; throws unless the text is "{...}".
size_t object_body_start(const std::string& s) {
  const size_t i = skip_space(s, 0);
  if (i >= s.size() || s[i] != '{') throw bad("no opening brace", i);
  size_t end = s.size();
  while (end > i && (s[end - 1] == ' ' || s[end - 1] == '\n' || s[end - 1] == '\r' || s[end - 1] == '\t')) --end;
  if (end == i || s[end - 1] != '}') throw bad("no closing brace", end);
  return i + 1;
}

}  // namespace

std::optional<std::string> json_top_level_value(const std::string& object_line, const std::string& key) {
  size_t i = skip_space(object_line, object_body_start(object_line));
  if (i < object_line.size() && object_line[i] == '}') return std::nullopt;
  std::optional<std::string> found;  // the whole line is read, so that a malformed one is an error
  for (;;) {
    if (i >= object_line.size() || object_line[i] != '"') throw bad("a key that is not a string", i);
    const size_t key_end = string_end(object_line, i);
    const std::string this_key = object_line.substr(i + 1, key_end - i - 2);
    i = skip_space(object_line, key_end);
    if (i >= object_line.size() || object_line[i] != ':') throw bad("no colon after a key", i);
    i = skip_space(object_line, i + 1);
    const size_t end = value_end(object_line, i);
    if (this_key == key && !found) found = object_line.substr(i, end - i);
    i = skip_space(object_line, end);
    if (i < object_line.size() && object_line[i] == ',') {
      i = skip_space(object_line, i + 1);
      continue;
    }
    if (i < object_line.size() && object_line[i] == '}') {
      if (skip_space(object_line, i + 1) != object_line.size()) throw bad("text after the closing brace", i + 1);
      return found;
    }
    throw bad("no comma or closing brace after a value", i);
  }
}

std::string json_prepend_fields(const std::string& object_line, const std::string& prefix_object) {
  const size_t body = object_body_start(object_line);
  const size_t prefix_body = object_body_start(prefix_object);
  const size_t prefix_close = prefix_object.rfind('}');
  const std::string prefix_fields = prefix_object.substr(prefix_body, prefix_close - prefix_body);
  const bool object_empty = object_line[skip_space(object_line, body)] == '}';
  if (prefix_fields.find_first_not_of(" \t") == std::string::npos) return object_line;
  return "{" + prefix_fields + (object_empty ? "" : ",") + object_line.substr(body);
}

}  // namespace rice
