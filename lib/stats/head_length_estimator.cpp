#include "head_length_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "median.h"

namespace rice {

HeadLengthEstimator::HeadLengthEstimator(const HeadLengthEstimatorParams& p) : params_(p) {
  if (p.window < 1 || p.min_kernels < 1 || p.min_kernels > p.window)
    throw std::invalid_argument("head-length estimator: need 1 <= min_kernels <= window");
  if (!(p.low > 0.0 && p.low < 1.0 && p.high > 1.0) || p.iterations < 1)
    throw std::invalid_argument("head-length estimator: need 0 < low < 1 < high and iterations >= 1");
}

void HeadLengthEstimator::add(double length_mm) {
  if (!(length_mm > 0.0) || !std::isfinite(length_mm)) return;
  lengths_.push_back(length_mm);
  if (lengths_.size() > params_.window) lengths_.pop_front();
}

double HeadLengthEstimator::estimate() const {
  if (lengths_.size() < params_.min_kernels) return NAN;
  std::vector<double> all(lengths_.begin(), lengths_.end());
  const size_t p90 = static_cast<size_t>(0.9 * static_cast<double>(all.size() - 1));
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(p90), all.end());
  double estimate = all[p90];
  std::vector<double> in_window;
  for (int it = 0; it < params_.iterations; ++it) {
    in_window.clear();
    for (double l : lengths_)
      if (l >= params_.low * estimate && l <= params_.high * estimate) in_window.push_back(l);
    if (in_window.empty()) break;
    estimate = median_of(in_window);
  }
  return estimate;
}

}  // namespace rice
