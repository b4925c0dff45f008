// Perimeter of an object from its 8-connected boundary trace.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

// Length of the object's outline, in pixels. The boundary pixel centres are an
// 8-connected chain; its length is estimated with the corner-count estimator
// of Vossepoel and Smeulders (1982): 0.980 per axial step, 1.406 per
// diagonal step, -0.091 per change of direction, which is unbiased for
// straight edges over all orientations (the plain 1 and sqrt(2) per step
// overestimates them by up to 8 %). The outline runs half a pixel outside the
// boundary pixel centres, which adds 2 pi x 0.5 = pi for a closed convex
// outline, so pi is added. A contour that is not a unit-step trace (polygon
// vertices) is measured as the polygon plus pi. Throws std::invalid_argument
// for an empty contour.
double perimeter_px(ContourView contour);

// The same estimate in a measuring plane where one pixel's x and y edges are
// the columns of cell (the Jacobian J of a calibration at the kernel): each
// chain step s counts its weight times |J s| / |s|, the corner and half-pixel
// terms times sqrt|det J|. perimeter(contour, identity) = perimeter_px; a
// uniform scale of 1/k mm per px gives perimeter_px / k.
double perimeter(ContourView contour, const cv::Matx22d& cell);

// Length of the closed polygon through the points (a sub-pixel boundary,
// which lies on the outline: nothing added). Throws std::invalid_argument
// for an empty polygon.
double polygon_perimeter(const std::vector<cv::Point2d>& polygon);

}  // namespace rice
