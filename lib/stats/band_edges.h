// Text form of length band edges ("0.25,0.5,0.75"), for properties and CLIs.
#pragma once

#include <string>
#include <vector>

namespace rice {

// Parses comma-separated increasing positive fractions. On failure returns
// false with an error naming what was wrong.
bool parse_band_edges(const std::string& text, std::vector<double>& edges, std::string& error);
std::string format_band_edges(const std::vector<double>& edges);

}  // namespace rice
