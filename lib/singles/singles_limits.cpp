#include "singles_limits.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "../stats/robust_mode.h"

namespace rice {

namespace {
constexpr double kLow = 0.8, kHigh = 1.25;  // the whole-kernel window, as for the head length
constexpr int kIterations = 3;
constexpr double kStartQuantile = 0.9;
}  // namespace

SinglesLimitsEstimator::SinglesLimitsEstimator(const SinglesLimitsParams& p) : params_(p) {
  if (p.window < 1 || p.min_candidates < 1 || p.min_candidates > p.window)
    throw std::invalid_argument("singles limits: need 1 <= min_candidates <= window");
  if (!(p.length_factor > 1.0) || !(p.width_factor > 1.0) || !std::isfinite(p.length_factor) ||
      !std::isfinite(p.width_factor))
    throw std::invalid_argument("singles limits: length_factor and width_factor must be finite and > 1");
}

void SinglesLimitsEstimator::add(double length_mm, double width_mm) {
  if (!std::isfinite(length_mm) || !std::isfinite(width_mm) || length_mm <= 0.0 || width_mm <= 0.0) return;
  lengths_.push_back(length_mm);
  widths_.push_back(width_mm);
  if (lengths_.size() > params_.window) {
    lengths_.pop_front();
    widths_.pop_front();
  }
}

double SinglesLimitsEstimator::whole_length_mm() const {
  if (!learned()) return NAN;
  std::vector<double> all(lengths_.begin(), lengths_.end());
  const double start = quantile_of(all, kStartQuantile);
  return windowed_median(all, start, kLow, kHigh, kIterations);
}

double SinglesLimitsEstimator::whole_width_mm() const {
  if (!learned()) return NAN;
  std::vector<double> all(widths_.begin(), widths_.end());
  const double start = quantile_of(all, kStartQuantile);
  return windowed_median(all, start, kLow, kHigh, kIterations);
}

LwcParams SinglesLimitsEstimator::lwc_params(const LwcParams& base) const {
  LwcParams warmup = base;
  warmup.max_length_mm = params_.warmup_max_length_mm;
  warmup.max_width_mm = params_.warmup_max_width_mm;
  const SinglesLimits l = limits(warmup);
  LwcParams out = base;
  out.max_length_mm = l.max_length_mm;
  out.max_width_mm = l.max_width_mm;
  return out;
}

SinglesLimits SinglesLimitsEstimator::limits(const LwcParams& fallback) const {
  SinglesLimits out;
  out.max_length_mm = fallback.max_length_mm;
  out.max_width_mm = fallback.max_width_mm;
  if (!learned()) return out;
  const double length = whole_length_mm(), width = whole_width_mm();
  if (!std::isfinite(length) || !std::isfinite(width)) return out;
  out.max_length_mm = params_.length_factor * length;
  out.max_width_mm = params_.width_factor * width;
  out.learned = true;
  return out;
}

}  // namespace rice
