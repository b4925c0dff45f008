// A kernel's length under any of the seven definitions of §2.4, in pixels.
//
// Every definition measures the object as the union of its pixel squares, as
// PARALLELPRINCIPALAXIS does (principal_axis.h): the boundary points are pixel
// centres, so measures along a line through centres add one pixel's extent
// along that line, |cos| + |sin| of its direction, and enclosing measures
// (calipers, boxes) enclose the pixel squares' corners. A horizontal bar of n
// pixels is n long under every definition but PRINCIPALAXIS (which is an
// ellipse fit: 2n / sqrt(3) for a long bar) and ROTATINGCALIPERS (its
// diagonal).
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "length_definition.h"

namespace rice {

struct LengthMeasure {
  double length = 0.0;  // pixels
  cv::Point2d end0;     // a segment of that length that shows it, image pixels
  cv::Point2d end1;
};

// The length of the object bounded by contour (8-connected outer boundary, or
// polygon vertices) under definition. Throws std::invalid_argument for an
// empty contour.
LengthMeasure measure_length(ContourView contour, LengthDefinition definition);

// One pixel square's extent along a direction: |cos| + |sin| of it (1 when the
// direction is the zero vector).
double pixel_extent_along(cv::Point2d direction);

}  // namespace rice
