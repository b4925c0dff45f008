#include "robust_mode.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace rice {

namespace {

using Window = std::pair<std::vector<double>::const_iterator, std::vector<double>::const_iterator>;

// The sorted values within [low m, high m].
Window window_of(const std::vector<double>& sorted, double m, double low, double high) {
  const auto lo = std::lower_bound(sorted.begin(), sorted.end(), low * m);
  const auto hi = std::upper_bound(lo, sorted.end(), high * m);
  return {lo, hi};
}

}  // namespace

double sorted_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  return sorted[static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1))];
}

double windowed_median(const std::vector<double>& sorted, double start, double low, double high, int iterations) {
  double m = start;
  for (int it = 0; it < iterations; ++it) {
    const auto [lo, hi] = window_of(sorted, m, low, high);
    const size_t n = static_cast<size_t>(hi - lo);
    if (n == 0) break;
    const double next = n % 2 ? lo[n / 2] : 0.5 * (lo[n / 2 - 1] + lo[n / 2]);
    if (next == m) break;  // a fixed point: the window, so the median, stays
    m = next;
  }
  return m;
}

std::vector<SampleMode> sample_modes(const std::vector<double>& sorted, double half_width, int iterations) {
  std::vector<SampleMode> modes;
  if (sorted.empty()) return modes;
  const double low = 1.0 - half_width, high = 1.0 + half_width;
  constexpr int kStarts = 19;  // quantiles 0.05 ... 0.95
  for (int q = 1; q <= kStarts; ++q) {
    const double m = windowed_median(sorted, sorted_quantile(sorted, 0.05 * q), low, high, iterations);
    const auto [lo, hi] = window_of(sorted, m, low, high);
    modes.push_back({m, static_cast<size_t>(hi - lo)});
  }
  std::sort(modes.begin(), modes.end(), [](const SampleMode& a, const SampleMode& b) { return a.centre < b.centre; });
  modes.erase(std::unique(modes.begin(), modes.end(),
                          [](const SampleMode& a, const SampleMode& b) { return a.centre == b.centre; }),
              modes.end());
  return modes;
}

}  // namespace rice
