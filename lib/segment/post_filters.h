// Post-segmentation filters of §3.3.2 and object extraction.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "bordered_binary.h"

namespace rice {

struct PostFilterParams {
  double dust_area_px = 100.0;    // §3.3.2: under a tenth of a kernel is dust
  double clump_area_px = 2500.0;  // §3.3.2: over two kernels is a clump
};

// The same limits on the chute plane, so that they keep their meaning at any
// scale (ricesegment's dust-area-mm2, clump-area-mm2). The dust limit is the
// thesis's 100 px at its 12 px/mm. Its clump limit, 2,500 px (17.4 mm²), is
// "over two kernels" of its 6.6 x 2 mm long grain but less than one bold
// kernel: Ipsala kernels of the Koklu set are 21 mm² at the median and up to
// 28 mm² (docs/real-kernels.md), so 40 mm² keeps every single kernel of the
// five varieties and still flags a clump of two bold ones. Objects between
// the two limits go to the single-kernel test, which calls clumps touching.
struct PostFilterAreasMm2 {
  double dust_area_mm2 = 100.0 / 144.0;  // 0.69 mm²: §3.3.2's 100 px at 12 px/mm
  double clump_area_mm2 = 40.0;          // measured on real kernels (above); §3.3.2 had 17.4 mm²
};

// The limits in pixels for pixels of pixel_area_mm2 each (the calibration's
// Calibration::pixel_area_mm2 where the frame is measured). Throws
// std::invalid_argument unless pixel_area_mm2 is a positive number.
PostFilterParams post_filter_params_in_px(const PostFilterAreasMm2& areas, double pixel_area_mm2);

// One connected foreground object (holes filled, 8-connected).
struct SegmentedObject {
  Contour contour;          // outer boundary pixels, 8-connected, in image pixels
  double area_px = 0.0;     // pixel count of the filled object
  cv::Rect bbox;            // in image pixels
  cv::Point2d centroid_px;  // centre of mass of the filled object
  bool touches_edge = false;
  SegmentFlag flag = SegmentFlag::kept;
};

// Extracts the objects of a binary image (non-zero = foreground) and flags
// each by the filters of §3.3.2 (dust, clump, edge; edge wins over the area
// filters). Holes are filled: an object is everything inside an outermost
// boundary (islands inside a hole belong to it). Objects come in a deterministic order: by bbox top (y), then bbox
// left (x). area_px is exact (the filled object's pixel count), touches_edge
// is set when a pixel lies on the first or last row or column. Dust is
// area_px < dust_area_px, clump area_px > clump_area_px. Throws
// std::invalid_argument for an empty or non-CV_8UC1 binary (any stride is
// fine) or invalid parameters (dust_area_px >= 0, clump_area_px >= dust_area_px).
std::vector<SegmentedObject> extract_objects(const cv::Mat& binary,
                                             const PostFilterParams& params);

// The same objects from the frame of a BorderedBinary, traced where it lies
// (no copy of the frame). The frame's non-zero pixels may change value
// (they stay non-zero).
std::vector<SegmentedObject> extract_objects(BorderedBinary& binary, const PostFilterParams& params);

}  // namespace rice
