#include "frame_gaps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rice {

FrameGapDetector::FrameGapDetector(const FrameGapParams& params) : params_(params) {
  if (params_.window_frames < 1) throw std::invalid_argument("FrameGapParams.window_frames must be >= 1");
}

uint64_t FrameGapDetector::update(int64_t counter, int64_t pts_ns, int64_t duration_ns) {
  uint64_t missing = 0;
  if (counter >= 0 && last_counter_ >= 0 && counter > last_counter_ + 1)
    missing = static_cast<uint64_t>(counter - last_counter_ - 1);
  if (pts_ns >= 0 && last_pts_ns_ >= 0 && pts_ns > last_pts_ns_) {
    const int64_t step = pts_ns - last_pts_ns_;
    if (duration_ns <= 0 && (interval_ns_ < 0 || step < interval_ns_)) interval_ns_ = step;
    const int64_t interval = duration_ns > 0 ? duration_ns : interval_ns_;
    if (interval > 0 && step * 2 > interval * 3)
      missing = std::max(missing, static_cast<uint64_t>(std::llround(static_cast<double>(step) / interval)) - 1);
  }
  last_counter_ = counter;
  last_pts_ns_ = pts_ns;
  total_ += missing;
  recent_ += missing;
  window_.push_back(missing);
  if (window_.size() > params_.window_frames) {
    recent_ -= window_.front();
    window_.pop_front();
  }
  return missing;
}

}  // namespace rice
