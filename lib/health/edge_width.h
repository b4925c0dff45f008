// How sharp a kernel's edges are: the distance over which the grey profile
// across the boundary falls from 90 % to 10 % of the contrast between the
// kernel's rim and the background (the 10-90 % edge width of optics). The
// profile is the one lib/length/subpixel_edge.h reads: along each boundary
// point's outward normal (the tangent over +-tangent_half_window points),
// bilinear samples from inside the boundary to outside it. A lens out of focus
// widens it: for a Gaussian blur of sigma s added to a sharp edge, the 10-90 %
// width grows towards 2.56 s.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

struct EdgeWidthParams {
  int point_step = 4;            // every point_step-th boundary point is measured
  int tangent_half_window = 3;   // as SubpixelEdgeParams
  double inside_px = 4.0;        // the profile runs from this far inside the boundary pixel centre ...
  double outside_px = 6.0;       // ... to this far outside (room for a blurred edge)
  double sample_step_px = 0.25;
  double min_relative_contrast = 0.25;  // (rim - background) at least this share of the rim level
};

// Median over the measured points of contour (an 8-connected outer trace in
// gray, CV_8UC1 or CV_16UC1) of the 90-to-10 % fall distance, in pixels. NaN
// when no point has the contrast (or lies with its profile inside the frame).
// Throws std::invalid_argument for an empty frame of another type or
// parameters out of range.
double edge_width_px(const cv::Mat& gray, ContourView contour, const EdgeWidthParams& params = EdgeWidthParams{});

}  // namespace rice
