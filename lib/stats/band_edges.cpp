#include "band_edges.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace rice {

bool parse_band_edges(const std::string& text, std::vector<double>& edges, std::string& error) {
  std::vector<double> parsed;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (item.empty() || errno != 0 || !end || *end != '\0' || !std::isfinite(v)) {
      error = "'" + item + "' is not a number";
      return false;
    }
    if (!(v > 0.0)) {
      error = "band edges must be positive fractions of the whole-kernel length";
      return false;
    }
    if (!parsed.empty() && !(v > parsed.back())) {
      error = "band edges must increase";
      return false;
    }
    parsed.push_back(v);
  }
  edges = parsed;
  return true;
}

std::string format_band_edges(const std::vector<double>& edges) {
  std::string out;
  for (size_t i = 0; i < edges.size(); ++i) {
    // The fewest digits that read back as the same number (%g's six made 5.00000001 into 5).
    char buf[32];
    for (int digits = 6; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, edges[i]);
      if (std::strtod(buf, nullptr) == edges[i]) break;
    }
    out += (i ? "," : "") + std::string(buf);
  }
  return out;
}

}  // namespace rice
