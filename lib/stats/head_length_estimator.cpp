#include "head_length_estimator.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "robust_mode.h"

namespace rice {

HeadLengthEstimator::HeadLengthEstimator(const HeadLengthEstimatorParams& p) : params_(p) {
  if (p.window < 1 || p.min_kernels < 1 || p.min_kernels > p.window)
    throw std::invalid_argument("head-length estimator: need 1 <= min_kernels <= window");
  if (!(p.whole_share > 0.0 && p.whole_share < 1.0) || p.max_iterations < 1)
    throw std::invalid_argument("head-length estimator: need 0 < whole_share < 1 and max_iterations >= 1");
}

void HeadLengthEstimator::add(double length_mm) {
  if (!(length_mm > 0.0) || !std::isfinite(length_mm)) return;
  lengths_.push_back(length_mm);
  sorted_lengths_.add(length_mm);
  if (lengths_.size() > params_.window) {
    sorted_lengths_.evict(lengths_.front());
    lengths_.pop_front();
  }
}

double HeadLengthEstimator::estimate() const {
  if (lengths_.size() < params_.min_kernels) return NAN;
  const std::vector<double>& sorted = sorted_lengths_.sorted();
  // The window [whole_share L, infinity): every kernel the current L calls whole.
  return windowed_median(sorted, sorted_quantile(sorted, 0.9), params_.whole_share,
                         std::numeric_limits<double>::infinity(), params_.max_iterations);
}

}  // namespace rice
