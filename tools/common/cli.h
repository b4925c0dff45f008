// A small option parser for the project's command-line tools: --name VALUE or
// --name=VALUE, typed targets, generated --help, errors that name the option.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace rice_cli {

class Options {
 public:
  Options(std::string usage, std::string description) : usage_(std::move(usage)), description_(std::move(description)) {}

  Options& real(const char* name, const char* metavar, double* target, const char* help) {
    return add({name, metavar, Kind::real, target, help});
  }
  Options& integer(const char* name, const char* metavar, long long* target, const char* help) {
    return add({name, metavar, Kind::integer, target, help});
  }
  Options& integer(const char* name, const char* metavar, int* target, const char* help) {
    return add({name, metavar, Kind::int32, target, help});
  }
  // A count or seed: no sign, up to 2^64 - 1.
  Options& unsigned64(const char* name, const char* metavar, uint64_t* target, const char* help) {
    return add({name, metavar, Kind::uint64, target, help});
  }
  Options& text(const char* name, const char* metavar, std::string* target, const char* help) {
    return add({name, metavar, Kind::text, target, help});
  }
  Options& texts(const char* name, const char* metavar, std::vector<std::string>* target, const char* help) {
    return add({name, metavar, Kind::texts, target, help});
  }
  Options& flag(const char* name, bool* target, const char* help) { return add({name, nullptr, Kind::flag, target, help}); }
  // The option added last refuses an empty value ("--name ''").
  Options& refuse_empty() {
    options_.back().refuse_empty = true;
    return *this;
  }
  // parse() then only reports --help through *stop: the caller prints its own.
  Options& caller_prints_help() {
    caller_prints_help_ = true;
    return *this;
  }
  // An option whose setter parses the value itself (metavar nullptr: a flag,
  // the setter gets ""); a setter throws std::exception with a message that
  // names the option.
  Options& custom(const char* name, const char* metavar, std::function<void(const std::string&)> setter,
                  const char* help) {
    Option o{name, metavar, Kind::custom, nullptr, help};
    o.setter = std::move(setter);
    return add(std::move(o));
  }

  // Parses argv[first..]; positional arguments go to positionals. Returns 0 to
  // go on, or the exit code to return (0 after --help, 2 after an error).
  int parse(int argc, char** argv, int first, std::vector<std::string>* positionals = nullptr, bool* stop = nullptr) {
    if (stop) *stop = false;
    for (int i = first; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        if (!caller_prints_help_) print_help();
        if (stop) *stop = true;
        return 0;
      }
      if (arg.rfind("--", 0) != 0) {
        if (!positionals) return error("unexpected argument '" + arg + "'");
        positionals->push_back(arg);
        continue;
      }
      std::string name = arg.substr(2), value;
      bool has_value = false;
      const size_t eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      const Option* o = find(name);
      if (!o) return error("unknown option --" + name);
      if (o->kind == Kind::flag || (o->kind == Kind::custom && !o->metavar)) {
        if (has_value) return error("--" + name + " takes no value");
        if (o->kind == Kind::flag) *static_cast<bool*>(o->target) = true;
        if (o->kind == Kind::custom && !call(*o, "")) return 2;
        continue;
      }
      if (!has_value) {
        if (i + 1 >= argc) return error("--" + name + " needs a value");
        value = argv[++i];
      }
      if (o->kind == Kind::custom) {
        if (!call(*o, value)) return 2;
        continue;
      }
      std::string why;
      if (!set(*o, value, why)) return error("--" + name + ": " + why);
    }
    return 0;
  }

  void print_help() const {
    std::printf("Usage: %s\n%s\n\n", usage_.c_str(), description_.c_str());
    print_options();
  }

  // The options' list alone (for a tool that prints its own introduction).
  void print_options() const {
    std::printf("Options (--name VALUE or --name=VALUE):\n");
    for (const Option& o : options_) {
      std::string left = std::string("--") + o.name + (o.metavar ? std::string(" ") + o.metavar : "");
      std::printf("  %-28s %s%s\n", left.c_str(), o.help, default_text(o).c_str());
    }
    std::printf("  %-28s %s\n", "--help", "show this help and exit");
  }

  int error(const std::string& message) const {
    std::fprintf(stderr, "%s: %s (see --help)\n", program().c_str(), message.c_str());
    return 2;
  }

 private:
  enum class Kind { real, integer, int32, uint64, text, texts, flag, custom };
  struct Option {
    const char* name;
    const char* metavar;
    Kind kind;
    void* target;
    const char* help;
    std::function<void(const std::string&)> setter = nullptr;  // Kind::custom
    bool refuse_empty = false;
  };
  // Runs a custom option's setter; false after printing its error.
  bool call(const Option& o, const std::string& value) const {
    try {
      o.setter(value);
    } catch (const std::exception& e) {
      error(e.what());
      return false;
    }
    return true;
  }
  Options& add(Option o) {
    options_.push_back(o);
    return *this;
  }
  const Option* find(const std::string& name) const {
    for (const Option& o : options_)
      if (name == o.name) return &o;
    return nullptr;
  }
  // The usage up to its first " [" ("rice-eval segment [OPTION...]" names
  // "rice-eval segment"), else its first word.
  std::string program() const {
    const size_t options = usage_.find(" [");
    return usage_.substr(0, options != std::string::npos ? options : usage_.find(' '));
  }
  static std::string default_text(const Option& o) {
    char buf[64];
    switch (o.kind) {
      case Kind::real:
        if (std::isnan(*static_cast<double*>(o.target))) return "";  // NaN: not given, no default
        std::snprintf(buf, sizeof buf, " [%g]", *static_cast<double*>(o.target));
        return buf;
      case Kind::integer: std::snprintf(buf, sizeof buf, " [%lld]", *static_cast<long long*>(o.target)); return buf;
      case Kind::int32: std::snprintf(buf, sizeof buf, " [%d]", *static_cast<int*>(o.target)); return buf;
      case Kind::uint64:
        std::snprintf(buf, sizeof buf, " [%llu]", static_cast<unsigned long long>(*static_cast<uint64_t*>(o.target)));
        return buf;
      case Kind::text: {
        const std::string& s = *static_cast<std::string*>(o.target);
        return s.empty() ? "" : " [" + s + "]";
      }
      default: return "";
    }
  }
  static bool set(const Option& o, const std::string& value, std::string& why) {
    char* end = nullptr;
    errno = 0;
    if (o.refuse_empty && value.empty()) {
      why = "'' is not a valid value";
      return false;
    }
    switch (o.kind) {
      case Kind::real: {
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end || errno || !std::isfinite(v)) {
          why = "'" + value + "' is not a number";
          return false;
        }
        *static_cast<double*>(o.target) = v;
        return true;
      }
      case Kind::integer: {
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (value.empty() || *end || errno) {
          why = "'" + value + "' is not an integer";
          return false;
        }
        *static_cast<long long*>(o.target) = v;
        return true;
      }
      case Kind::int32: {
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (value.empty() || *end || errno || v < -2147483647LL || v > 2147483647LL) {
          why = "'" + value + "' is not an integer";
          return false;
        }
        *static_cast<int*>(o.target) = static_cast<int>(v);
        return true;
      }
      case Kind::uint64: {
        const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
        if (value.empty() || value[0] == '-' || *end || errno) {
          why = "'" + value + "' is not a whole number";
          return false;
        }
        *static_cast<uint64_t*>(o.target) = v;
        return true;
      }
      case Kind::text: *static_cast<std::string*>(o.target) = value; return true;
      case Kind::texts: static_cast<std::vector<std::string>*>(o.target)->push_back(value); return true;
      case Kind::flag:
      case Kind::custom: return true;
    }
    return false;
  }
  std::string usage_, description_;
  std::vector<Option> options_;
  bool caller_prints_help_ = false;
};

}  // namespace rice_cli
