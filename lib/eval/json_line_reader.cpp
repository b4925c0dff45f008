#include "json_line_reader.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rice {

namespace {

struct Parser {
  const std::string& s;
  size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("JSON: " + what + " at character " + std::to_string(i));
  }
  void skip() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) ++i;
  }
  void expect(char c) {
    skip();
    if (i >= s.size() || s[i] != c) fail(std::string("expected '") + c + "'");
    ++i;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s.compare(i, w.size(), w) == 0) {
      i += w.size();
      return true;
    }
    return false;
  }
  std::string string_value() {
    expect('"');
    std::string out;
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\') {
        if (++i >= s.size()) fail("unterminated escape");
        switch (s[i]) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'u':
            if (i + 4 >= s.size()) fail("short \\u escape");
            out += static_cast<char>(std::strtol(s.substr(i + 1, 4).c_str(), nullptr, 16));
            i += 4;
            break;
          default: out += s[i];
        }
        ++i;
      } else {
        out += s[i++];
      }
    }
    if (i >= s.size()) fail("unterminated string");
    ++i;
    return out;
  }
  double number_value() {
    const char* begin = s.c_str() + i;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a value");
    i += static_cast<size_t>(end - begin);
    return v;
  }
  // {"key": <member(key)>, ...}: the braces, keys and commas of an object;
  // member reads each value.
  template <typename Member>
  void object(Member member) {
    expect('{');
    skip();
    if (i < s.size() && s[i] == '}') {
      ++i;
      return;
    }
    for (;;) {
      skip();
      const std::string key = string_value();
      expect(':');
      member(key);
      skip();
      if (i < s.size() && s[i] == ',') {
        ++i;
        continue;
      }
      expect('}');
      return;
    }
  }
  // [ {"k": "text" or number, ...}, ... ] after the '[': flat objects only.
  JsonValue object_array() {
    JsonValue v;
    v.kind = JsonValue::Kind::object_array;
    for (;;) {
      std::map<std::string, std::string> flat;
      object([&](const std::string& key) {
        skip();
        const size_t start = i;
        if (i < s.size() && s[i] == '"') {
          flat[key] = string_value();
        } else {
          number_value();
          flat[key] = s.substr(start, i - start);
        }
      });
      v.objects.push_back(std::move(flat));
      skip();
      if (i < s.size() && s[i] == ',') {
        ++i;
        skip();
        continue;
      }
      expect(']');
      return v;
    }
  }
  // A nested object, kept as its text: its braces matched outside strings.
  JsonValue nested_object() {
    JsonValue v;
    v.kind = JsonValue::Kind::object;
    const size_t start = i;
    int depth = 0;
    while (i < s.size()) {
      if (s[i] == '"') {
        string_value();
        continue;
      }
      if (s[i] == '{') ++depth;
      if (s[i] == '}' && --depth == 0) {
        v.string = s.substr(start, ++i - start);
        return v;
      }
      ++i;
    }
    fail("unterminated object");
  }
  JsonValue value() {
    skip();
    JsonValue v;
    if (i >= s.size()) fail("expected a value");
    if (s[i] == '{') return nested_object();
    if (s[i] == '"') {
      v.kind = JsonValue::Kind::string;
      v.string = string_value();
    } else if (literal("null")) {
      v.kind = JsonValue::Kind::null;
    } else if (literal("true") || literal("false")) {
      v.kind = JsonValue::Kind::boolean;
      v.boolean = s[i - 1] == 'e' && s[i - 2] == 'u';
    } else if (s[i] == '[') {
      ++i;
      v.kind = JsonValue::Kind::number_array;
      skip();
      if (i < s.size() && s[i] == ']') {
        ++i;
        return v;
      }
      if (i < s.size() && s[i] == '{') return object_array();
      for (;;) {
        skip();
        v.numbers.push_back(literal("null") ? NAN : number_value());
        skip();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        expect(']');
        break;
      }
    } else {
      v.kind = JsonValue::Kind::number;
      v.number = number_value();
    }
    return v;
  }
};

}  // namespace

JsonObject parse_json_line(const std::string& line) {
  Parser p{line};
  JsonObject out;
  p.object([&](const std::string& key) { out[key] = p.value(); });
  return out;
}

double json_number(const JsonObject& object, const std::string& key) {
  const auto it = object.find(key);
  return it != object.end() && it->second.kind == JsonValue::Kind::number ? it->second.number : NAN;
}

}  // namespace rice
