// A kernel's length under any of the seven definitions of §2.4.
//
// The ContourView overloads measure in image pixels with the pixel-square
// model: the object is the union of its pixel squares, as
// PARALLELPRINCIPALAXIS does (principal_axis.h): the boundary points are pixel
// centres, so measures along a line through centres add one pixel's extent
// along that line, |cos| + |sin| of its direction, and enclosing measures
// (calipers, boxes) enclose the pixel squares' corners. A horizontal bar of n
// pixels is n long under every definition but PRINCIPALAXIS (which is an
// ellipse fit: 2n / sqrt(3) for a long bar) and ROTATINGCALIPERS (its
// diagonal). The PlaneOutline overloads measure in any plane (millimetres
// through a Calibration) and on either boundary model (plane_outline.h).
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "length_definition.h"
#include "plane_outline.h"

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

// The same on an outline in any measuring plane (plane_outline.h: image
// pixels, millimetres through a Calibration, pixel squares or a sub-pixel
// boundary); length and ends in the plane's units. PRINCIPALAXIS,
// PARALLELPRINCIPALAXIS and LONGESTCENTROIDCHORD use the outline's region
// moments, the others only its points and cells.
LengthMeasure measure_length(const PlaneOutline& outline, LengthDefinition definition);

// One pixel square's extent along a direction: |cos| + |sin| of it (1 when the
// direction is the zero vector).
double pixel_extent_along(cv::Point2d direction);

}  // namespace rice
