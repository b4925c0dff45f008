#include "head_length_estimator.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "robust_mode.h"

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
  const double start = quantile_of(all, 0.9);
  return windowed_median(all, start, params_.low, params_.high, params_.iterations);
}

}  // namespace rice
