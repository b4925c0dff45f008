// PARALLELPRINCIPALAXIS length (§2.4, eq. 2.21-2.22) and the width along the
// minor axis.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "plane_outline.h"

namespace rice {

struct AxisMeasure {
  double length = 0.0;     // extent along the principal axis
  double width = 0.0;      // extent along the minor axis
  double angle_rad = 0.0;  // principal-axis angle phi, atan2 convention, image coordinates
  cv::Point2d centroid;    // centre of the region (ellipse of inertia)
  cv::Point2d length_end0; // ends of the length line through the centroid,
  cv::Point2d length_end1; // along the principal axis
  // PRINCIPALAXIS (§2.4, Fig. 2.5.1): the major-axis length of the ellipse of
  // inertia, 4 sqrt(lambda_max), lambda_max the larger eigenvalue of the
  // covariance of the pixel squares (that of the pixel centres plus 1/12, a
  // unit square's variance). Exactly 2a for an ellipse of semi-axis a in the
  // continuum; 2 L / sqrt(3) for a thin L-long bar.
  double inertia_length = 0.0;
};

// Principal axis from the second central moments of the region bounded by the
// contour; length = max - min of the boundary points projected on it (eq.
// 2.22). The boundary points are pixel centres, so the extent of one pixel
// along the axis, |cos phi| + |sin phi|, is added: the length is that of the
// union of the object's pixel squares (for a horizontal bar of n pixels: n).
// Same for the width along the minor axis. Units: pixels.
//
// The moments are those of the filled region's pixels (the contour rasterised,
// holes filled), not of the contour polygon: the polygon through the boundary
// pixel centres has no area on one-pixel-thin parts, which would tilt the axis
// (and leave a single pixel or a line with no axis at all). A single pixel
// gives length = width = 1 and angle 0; a region with equal principal moments
// (a square, a disc) gets angle 0. angle_rad is in (-pi/2, pi/2], measured from
// +x towards +y (image rows grow downwards, so as cv::ellipse draws angles).
// length_end0/1 span exactly `length` (the pixel extent included), end0 on the
// lower projection. Throws std::invalid_argument for an empty contour.
AxisMeasure parallel_principal_axis(ContourView contour);

// The same with the region already rasterised, e.g. by fill_contour_region:
// region_mask (CV_8UC1, non-zero inside) holds the filled object, its pixel
// (0, 0) at image position region_origin.
AxisMeasure parallel_principal_axis(ContourView contour, const cv::Mat& region_mask,
                                    cv::Point region_origin);

// The same on an outline in any measuring plane (plane_outline.h): the axis
// from outline.covariance, the length and width the boundary points' extent
// plus one cell's extent along each axis (none on a sub-pixel boundary),
// everything in the plane's units (mm after to_millimetres). inertia_length
// is 4 sqrt(lambda_max) of outline.covariance.
AxisMeasure parallel_principal_axis(const PlaneOutline& outline);

// Rasterises the region bounded by the contour (boundary included, holes
// filled: exactly the 8-connected object whose outer boundary findContours
// traced) into a CV_8UC1 mask, 255 inside, 0 outside, covering the contour's
// bounding box grown by `padding` pixels on every side. *origin receives the
// image position of the mask's pixel (0, 0). A contour of vertices only
// (CHAIN_APPROX_SIMPLE) is filled as the polygon through them. Throws
// std::invalid_argument for an empty contour or a negative padding.
cv::Mat fill_contour_region(ContourView contour, int padding, cv::Point* origin);

}  // namespace rice
