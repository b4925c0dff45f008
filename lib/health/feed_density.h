// How the feed runs: kernels per frame and the share of them that touch
// another (thesis §4.4: the more kernels in view, the more lie in contact and
// cannot be measured as singles), and frames since the last kernel was seen.
#pragma once

#include <cstdint>

namespace rice {

struct FeedDensityParams {
  double window_frames = 60.0;  // exponential smoothing of the counts and of the frames' touching shares
};

// One frame's objects by status: kernels = every object but dust (singles,
// touching, clumps and edge objects); touching = touching + clump.
struct FeedCounts {
  uint64_t kernels = 0;
  uint64_t singles = 0;
  uint64_t touching = 0;
};

class FeedDensityMonitor {
 public:
  // Throws std::invalid_argument for window_frames < 1.
  explicit FeedDensityMonitor(const FeedDensityParams& params = FeedDensityParams{});
  void update(const FeedCounts& counts);
  uint64_t frames() const { return frames_; }
  double kernels_per_frame() const;  // smoothed; NaN before any frame
  // The frames' touching / (singles + touching), the share of whole-kernel
  // objects that could not be measured as singles, smoothed over the frames
  // that have any (each frame weighs the same, so a dense spell neither
  // lingers after it ends nor waits for its counts to outweigh the past).
  // NaN before any.
  double touching_share() const;
  double whole_per_frame() const { return singles_ + touching_; }  // smoothed singles + touching
  uint64_t frames_without_kernels() const { return frames_without_kernels_; }

 private:
  FeedDensityParams params_;
  uint64_t frames_ = 0;
  double kernels_ = 0.0, singles_ = 0.0, touching_ = 0.0;  // smoothed per frame
  double share_ = 0.0;
  uint64_t share_frames_ = 0;
  uint64_t frames_without_kernels_ = 0;
};

}  // namespace rice
