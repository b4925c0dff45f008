// PARALLELPRINCIPALAXIS length (§2.4, eq. 2.21-2.22) and the width along the
// minor axis.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

struct AxisMeasure {
  double length = 0.0;     // extent along the principal axis
  double width = 0.0;      // extent along the minor axis
  double angle_rad = 0.0;  // principal-axis angle phi, atan2 convention, image coordinates
  cv::Point2d centroid;    // centre of the region (ellipse of inertia)
  cv::Point2d length_end0; // ends of the length line through the centroid,
  cv::Point2d length_end1; // along the principal axis
};

// Principal axis from the second central moments of the region bounded by the
// contour; length = max - min of the boundary points projected on it (eq.
// 2.22). The boundary points are pixel centres, so the extent of one pixel
// along the axis, |cos phi| + |sin phi|, is added: the length is that of the
// union of the object's pixel squares (for a horizontal bar of n pixels: n).
// Same for the width along the minor axis. Units: pixels.
AxisMeasure parallel_principal_axis(ContourView contour);

}  // namespace rice
