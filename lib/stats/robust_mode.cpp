#include "robust_mode.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace rice {

double quantile_of(std::vector<double>& values, double q) {
  if (values.empty()) return NAN;
  const size_t rank = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
  return values[rank];
}

double windowed_median(const std::vector<double>& values, double start, double low, double high, int iterations) {
  double estimate = start;
  std::vector<double> in_window;
  for (int it = 0; it < iterations; ++it) {
    in_window.clear();
    for (double v : values)
      if (v >= low * estimate && v <= high * estimate) in_window.push_back(v);
    if (in_window.empty()) break;
    estimate = median_of(in_window);
  }
  return estimate;
}

}  // namespace rice
