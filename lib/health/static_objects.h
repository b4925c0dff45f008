// Objects that stay put: dirt on the glass, a stuck kernel, a scratch that
// catches the light. Kernels slide through the frame, so any one place holds
// an object's centre in a few frames in a thousand; a place that holds one in
// most recent frames is something on the glass, not in the flow.
//
// The frame is divided into square cells. Each cell keeps its presence, the
// share of recent frames (exponential smoothing over window_frames) in which
// an object's centroid fell in it, and where those centroids lay. A static
// object is a peak of the presence summed over 3 x 3 cells (a centroid that
// wanders across a cell border counts once) of at least min_presence.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice {

struct StaticObjectParams {
  int cell_px = 8;              // cell side in pixels (two thirds of a millimetre at 12 px/mm)
  double window_frames = 40.0;  // smoothing of each cell's presence
  double min_presence = 0.5;    // seen in at least about half the recent frames
};

class StaticObjectDetector {
 public:
  // Throws std::invalid_argument for cell_px < 1, window_frames < 1 or min_presence outside (0, 1].
  explicit StaticObjectDetector(const StaticObjectParams& params = StaticObjectParams{});
  // One frame's object centroids (pixels). A change of frame size starts afresh.
  void update(cv::Size frame_size, const std::vector<cv::Point2d>& centroids);
  // Where the static objects are (their mean centroid, pixels), the most persistent first.
  std::vector<cv::Point2d> static_positions() const;

 private:
  StaticObjectParams params_;
  cv::Size frame_size_;
  cv::Mat presence_;    // CV_32F per cell
  cv::Mat position_x_;  // CV_32F per cell: smoothed centroid of its hits
  cv::Mat position_y_;
};

}  // namespace rice
