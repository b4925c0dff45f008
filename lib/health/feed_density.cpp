#include "feed_density.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rice {

FeedDensityMonitor::FeedDensityMonitor(const FeedDensityParams& params) : params_(params) {
  if (!(params_.window_frames >= 1.0)) throw std::invalid_argument("FeedDensityParams.window_frames must be >= 1");
}

void FeedDensityMonitor::update(const FeedCounts& c) {
  ++frames_;
  const double weight = std::max(1.0 / params_.window_frames, 1.0 / static_cast<double>(frames_));
  kernels_ += weight * (static_cast<double>(c.kernels) - kernels_);
  singles_ += weight * (static_cast<double>(c.singles) - singles_);
  touching_ += weight * (static_cast<double>(c.touching) - touching_);
  frames_without_kernels_ = c.kernels ? 0 : frames_without_kernels_ + 1;
  const uint64_t whole = c.singles + c.touching;
  if (whole > 0) {
    ++share_frames_;
    const double share_weight = std::max(1.0 / params_.window_frames, 1.0 / static_cast<double>(share_frames_));
    share_ += share_weight * (static_cast<double>(c.touching) / static_cast<double>(whole) - share_);
  }
}

double FeedDensityMonitor::kernels_per_frame() const {
  return frames_ ? kernels_ : std::numeric_limits<double>::quiet_NaN();
}

double FeedDensityMonitor::touching_share() const {
  return share_frames_ ? share_ : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace rice
