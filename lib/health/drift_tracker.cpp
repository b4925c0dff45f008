#include "drift_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rice {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

DriftTracker::DriftTracker(const DriftParams& params) : params_(params) {
  if (!(params_.window_samples >= 1.0)) throw std::invalid_argument("DriftParams.window_samples must be >= 1");
  if (params_.reference_samples < 1) throw std::invalid_argument("DriftParams.reference_samples must be >= 1");
}

void DriftTracker::add(double sample) {
  if (!std::isfinite(sample)) return;
  ++samples_;
  // A running mean until the window is full, then exponential smoothing.
  const double weight = std::max(1.0 / params_.window_samples, 1.0 / static_cast<double>(samples_));
  smoothed_ += weight * (sample - smoothed_);
  if (samples_ <= params_.reference_samples) reference_sum_ += sample;
}

double DriftTracker::value() const { return samples_ ? smoothed_ : kNaN; }

double DriftTracker::reference() const {
  return has_reference() ? reference_sum_ / static_cast<double>(params_.reference_samples) : kNaN;
}

double DriftTracker::ratio() const {
  const double r = reference();
  return std::isfinite(r) && r != 0.0 ? value() / r : kNaN;
}

double DriftTracker::drift() const { return value() - reference(); }

}  // namespace rice
