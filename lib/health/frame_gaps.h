// Frames the camera lost: gaps in its frame counter (GStreamer buffer
// offsets, as ricesimsrc numbers them) and in the timestamps (a step longer
// than 1.5 frame intervals: a source that numbers the frames it delivers, not
// those the camera took, still shows the gap in time). The larger of the two
// counts.
#pragma once

#include <cstdint>
#include <deque>

namespace rice {

struct FrameGapParams {
  uint64_t window_frames = 50;  // "recent": drops within the last this many frames received
};

class FrameGapDetector {
 public:
  // Throws std::invalid_argument for window_frames < 1.
  explicit FrameGapDetector(const FrameGapParams& params = FrameGapParams{});
  // One frame received: its counter (-1: none), timestamp and duration in ns
  // (-1: none). Returns the frames missing just before it. A counter or
  // timestamp that goes backwards counts no gap.
  uint64_t update(int64_t counter, int64_t pts_ns, int64_t duration_ns);
  uint64_t dropped_total() const { return total_; }
  uint64_t dropped_recent() const { return recent_; }  // within the last window_frames frames received

 private:
  FrameGapParams params_;
  int64_t last_counter_ = -1, last_pts_ns_ = -1;
  int64_t interval_ns_ = -1;  // the smallest step seen between frames, when the duration is unknown
  uint64_t total_ = 0, recent_ = 0;
  std::deque<uint64_t> window_;  // missing counts of the last frames received
};

}  // namespace rice
