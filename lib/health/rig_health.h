// The self-checks of the rig, frame by frame: is the measurement itself still
// good? Each measure has its own file (background_level, kernel_brightness,
// edge_width, static_objects, feed_density, frame_gaps); this runs them on
// one frame's pixels and objects, keeps their history, and turns them into
// conditions with stable codes (docs/health.md):
//   light_drift  kernel brightness off its level at the start
//   focus_drift  kernel edges wider than at the start
//   glass_dirt   objects that stay at the same place
//   feed_dense   too many kernels touch
//   no_kernels   no kernel in many frames (the feed stopped)
//   frame_drops  the camera lost frames
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "../stats/batch_warnings.h"
#include "drift_tracker.h"
#include "edge_width.h"
#include "feed_density.h"
#include "frame_gaps.h"
#include "static_objects.h"

namespace rice {

// Thresholds measured on clean and faulty simulations (docs/health.md gives
// the figures each default rests on).
struct RigHealthParams {
  DriftParams brightness{60.0, 300};  // per single kernel
  DriftParams edge{60.0, 300};        // per single kernel
  DriftParams background{40.0, 20};    // per frame
  EdgeWidthParams edge_width;
  int max_edge_kernels_per_frame = 8;  // edge widths of at most this many singles per frame (cost)
  StaticObjectParams static_objects;
  FeedDensityParams feed;
  FrameGapParams gaps;
  double max_light_drift = 0.15;        // light_drift: |brightness / reference - 1| above this
  double max_edge_width_ratio = 1.35;   // focus_drift: edge width / reference above this
  // What counts as a kernel for the feed, light and focus checks: an object
  // (not dust) at least this share of the reference kernel contrast
  // (brightness - background, once known) above the background. With no
  // kernels in view the segmenter's adaptive thresholds pick up background
  // noise as dim objects (measured: about 37 per 320 x 240 frame), which
  // must count neither as a flow nor as dim kernels.
  double min_kernel_contrast_share = 0.3;
  double max_touching_share = 0.25;      // feed_dense: smoothed touching share above this ...
  uint64_t min_feed_frames = 20;        // ... once this many frames were seen
  double min_whole_per_frame = 1.0;     // ... and the smoothed singles + touching per frame reach this (a feed
                                        // coming back after a stop: its first kernels are no share)
  uint64_t no_kernels_frames = 20;      // no_kernels: this many frames in a row without a kernel
  uint64_t max_dropped_frames = 0;      // frame_drops: more than this many lost in the recent window
  // A condition ends only once its measure has been back for this many frames
  // (a measure hovering at its threshold would otherwise start and end it
  // every few frames).
  uint64_t hold_frames = 10;
};

// Throws std::invalid_argument naming the offending field.
void validate(const RigHealthParams& params);

// What the checks read of one object (ricesegment and ricesingles' record).
struct HealthObject {
  ObjectStatus status = ObjectStatus::unknown;
  cv::Rect bbox;
  cv::Point2d centroid_px;
  double area_px = 0.0;
  ContourView contour;
};

struct HealthFrameInput {
  cv::Mat gray;  // CV_8UC1 or CV_16UC1 (a view; not kept)
  std::vector<HealthObject> objects;
  uint64_t frame_index = 0;   // the stream's count of frames received
  int64_t counter = -1;       // the camera's frame counter; -1: none
  int64_t pts_ns = -1, duration_ns = -1;
};

// The figures after one frame (NaN: not yet known) and the conditions on.
struct FrameHealth {
  uint64_t frame = 0;  // the camera's frame counter when the source gives one, else the count of frames received
  double background_level = 0.0, background_reference = 0.0, background_drift = 0.0;  // grey levels
  double kernel_brightness = 0.0, kernel_brightness_reference = 0.0, kernel_brightness_ratio = 0.0;
  double edge_width_px = 0.0, edge_width_reference_px = 0.0, edge_width_ratio = 0.0;
  double kernels_per_frame = 0.0, touching_share = 0.0;
  uint64_t frames_without_kernels = 0;
  uint64_t dropped_frames = 0, dropped_frames_recent = 0;
  std::vector<cv::Point2d> glass_dirt;  // pixels
  std::vector<BatchWarning> warnings;   // in the code order above
};

class RigHealth {
 public:
  explicit RigHealth(const RigHealthParams& params = RigHealthParams{});  // validates
  FrameHealth update(const HealthFrameInput& frame);
  const RigHealthParams& params() const { return params_; }

 private:
  struct Held {
    BatchWarning warning;
    uint64_t last_frame;
  };
  void hold(std::vector<BatchWarning>& warnings, uint64_t frame);
  std::vector<Held> held_;  // conditions seen within hold_frames
  RigHealthParams params_;
  DriftTracker brightness_, edge_, background_;
  StaticObjectDetector static_objects_;
  FeedDensityMonitor feed_;
  FrameGapDetector gaps_;
};

}  // namespace rice
