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

std::vector<SampleMode> sample_modes(const std::vector<double>& sorted, double half_width, int iterations) {
  std::vector<SampleMode> modes;
  if (sorted.empty()) return modes;
  const auto window = [&](double m) {
    const auto lo = std::lower_bound(sorted.begin(), sorted.end(), m * (1.0 - half_width));
    const auto hi = std::upper_bound(lo, sorted.end(), m * (1.0 + half_width));
    return std::make_pair(lo, hi);
  };
  constexpr int kStarts = 19;  // quantiles 0.05 ... 0.95
  for (int q = 1; q <= kStarts; ++q) {
    const size_t rank = static_cast<size_t>(0.05 * q * static_cast<double>(sorted.size() - 1));
    double m = sorted[rank];
    for (int it = 0; it < iterations; ++it) {
      const auto [lo, hi] = window(m);
      const size_t n = static_cast<size_t>(hi - lo);
      if (n == 0) break;
      const double next = n % 2 ? lo[n / 2] : 0.5 * (lo[n / 2 - 1] + lo[n / 2]);
      if (next == m) break;
      m = next;
    }
    const auto [lo, hi] = window(m);
    modes.push_back({m, static_cast<size_t>(hi - lo)});
  }
  std::sort(modes.begin(), modes.end(), [](const SampleMode& a, const SampleMode& b) { return a.centre < b.centre; });
  modes.erase(std::unique(modes.begin(), modes.end(),
                          [](const SampleMode& a, const SampleMode& b) { return a.centre == b.centre; }),
              modes.end());
  return modes;
}

}  // namespace rice
