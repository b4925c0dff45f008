// A quantity that should stay where it was when the line started: smoothed
// over the last samples, compared with its mean over the first ones. Used by
// the light and focus checks (kernel brightness, edge width) and the
// background level.
#pragma once

#include <cstdint>

namespace rice {

struct DriftParams {
  double window_samples = 200.0;    // exponential smoothing over about this many samples
  uint64_t reference_samples = 300;  // the reference: mean of the first this many samples
};

class DriftTracker {
 public:
  // Throws std::invalid_argument for window_samples < 1 or reference_samples < 1.
  explicit DriftTracker(const DriftParams& params = DriftParams{});
  void add(double sample);  // non-finite samples are ignored
  uint64_t samples() const { return samples_; }
  bool has_reference() const { return samples_ >= params_.reference_samples; }
  double value() const;      // the smoothed value; NaN before any sample
  double reference() const;  // NaN until reference_samples samples were seen
  double ratio() const;      // value / reference; NaN without a reference (or a zero one)
  double drift() const;      // value - reference; NaN without a reference

 private:
  DriftParams params_;
  uint64_t samples_ = 0;
  double smoothed_ = 0.0;
  double reference_sum_ = 0.0;
};

}  // namespace rice
