// One object found in a frame: what segmentation extracted and what the later
// stages (singles detection, length, classification) concluded about it.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rice {

// Outcome of the post-segmentation filters of §3.3.2 for one object.
enum class SegmentFlag {
  kept,   // passed every filter: a candidate for singles detection
  dust,   // fewer pixels than the dust area (§3.3.2 filter 3)
  clump,  // more pixels than the clump area (§3.3.2 filter 4)
  edge,   // touches the frame border (§3.3.2 filter 5)
};

// Status of an object after singles detection (§4.2).
enum class ObjectStatus {
  unknown,   // singles detection has not run
  single,    // one whole kernel: measured
  touching,  // LWC found two or more kernels (length, width or a corner)
  edge,      // cut by the frame border
  clump,     // obvious clump by area (§3.3.2)
  dust,      // smaller than a kernel fragment (§3.3.2)
};

enum class GrainClass { unknown, head, broken };

const char* to_string(SegmentFlag flag);
const char* to_string(ObjectStatus status);
const char* to_string(GrainClass grain_class);

inline double not_measured() { return std::numeric_limits<double>::quiet_NaN(); }

using Contour = std::vector<cv::Point>;

// A contiguous run of contour points that need not be owned by a
// std::vector (the GStreamer meta stores them in one flat array).
struct ContourView {
  const cv::Point* points = nullptr;
  size_t size = 0;

  ContourView() = default;
  ContourView(const cv::Point* p, size_t n) : points(p), size(n) {}
  ContourView(const Contour& c) : points(c.data()), size(c.size()) {}  // NOLINT: implicit by design
  const cv::Point& operator[](size_t i) const { return points[i]; }
  const cv::Point* begin() const { return points; }
  const cv::Point* end() const { return points + size; }
  bool empty() const { return size == 0; }
};

}  // namespace rice
