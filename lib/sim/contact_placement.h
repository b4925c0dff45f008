// One layer of kernels on the glass: a kernel placed where it would lie over
// kernels placed before is slid, in whole frame pixels, away from them until
// it only touches them. Kernels sliding down a glass chute in a sparse feed
// touch each other (the thesis's 10-20 % touching grains) but rest on the
// glass, not on each other; the boolean model's random centres alone would
// draw some over each other (docs/real-kernels.md, "The scene").
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

// A kernel's body in the frame: its footprint (CV_8U, non-zero inside) on
// roi, which may extend beyond the frame, and its centre in frame pixels.
struct PlacedBody {
  cv::Rect roi;
  cv::Mat mask;
  cv::Point2d centre;
};

// True when a and b share a pixel.
bool bodies_overlap(const PlacedBody& a, const PlacedBody& b);

// The whole-pixel shift that slides body off the bodies of placed it
// overlaps until it only touches them: along the direction from the centre of
// the first body it overlaps to its own centre (its own minor axis,
// perpendicular to axis_angle_rad, when the two centres are less than a pixel
// apart), one pixel at a time in x and y, to the last position that still
// shares pixels with one of placed before the first that shares none. The
// bodies then share a sliver at most one pixel thick: two outlines in contact
// seen at the frame's pixel, the pixels on the contact holding both kernels.
// (A free position would leave a seam of pixels each kernel covers less than
// half, which the segmentation separates: kernels a pixel apart, not in
// contact.) (0, 0) when body overlaps nothing. False when no free position
// lies within max_shift_px (the shift is then left undefined).
bool contact_shift(const PlacedBody& body, const std::vector<PlacedBody>& placed, double axis_angle_rad,
                   int max_shift_px, cv::Point* shift);

}  // namespace rice::sim
