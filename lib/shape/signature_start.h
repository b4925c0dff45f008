// The repeatable start and direction of a contour signature (§2.6.1): the
// contour is traced counter-clockwise and starts at the end of the principal
// axis that lies furthest from the centroid.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../calib/calibration.h"
#include "../core/object.h"

namespace rice {

// A closed contour (the last point joins the first) ready for a signature.
struct OrientedContour {
  std::vector<cv::Point2d> points;  // starts at the signature's start point; positive shoelace area
  std::vector<double> arc_position; // arc_position[i]: length along the contour from points[0] to points[i]
  double perimeter = 0.0;           // length of the closed contour
  cv::Point2d centroid;             // mean of the contour points (eq. 2.24-2.25)
  double axis_angle_rad = 0.0;      // principal axis, atan2 convention of the input frame
};

// The contour in millimetres: pixel coordinates divided by the scale.
// Throws std::invalid_argument for a non-positive or non-finite scale.
std::vector<cv::Point2d> contour_in_mm(ContourView contour_px, double pixels_per_mm);
// The contour mapped through a calibration (§3.0.1: calibrate the contour,
// not the image): each pixel point through Calibration::to_mm. For
// Calibration::uniform(s) the same as contour_in_mm(contour_px, s).
std::vector<cv::Point2d> contour_in_mm(ContourView contour_px, const Calibration& calibration);

// Orients a closed contour for a signature. The principal axis is that of the
// polygon's second moments of area (cv::moments), or of the points'
// covariance when the polygon has no area. The contour points are projected
// on the axis through the centroid; of the two points with the extreme
// projections (the first in contour order when several tie), the one further
// from the centroid is the start (the one of largest projection when both are
// as far). The direction is reversed if needed so that the shoelace area is
// positive, which makes the signature independent of how the contour was traced.
// Throws std::invalid_argument for fewer than 3 points, a non-finite point or
// a contour of zero perimeter.
OrientedContour orient_contour(const std::vector<cv::Point2d>& contour);

// m points (m >= 1) evenly spaced along the closed contour's arc length by
// linear interpolation between its points, the first at its start point:
// point i lies perimeter * i / m along the contour.
std::vector<cv::Point2d> resample_contour(const OrientedContour& contour, int m);

}  // namespace rice
