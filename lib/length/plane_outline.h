// An object's outline in a measuring plane: image pixels, or millimetres on
// the chute plane through a Calibration. §3.0.1: the chain calibrates the
// contour, not the image, so every length definition measures one of these.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../calib/calibration.h"
#include "../core/object.h"

namespace rice {

// What the boundary points of an outline stand for.
enum class BoundaryModel {
  // The object is the union of its pixels' squares; the boundary points are
  // the boundary pixels' centres and each stands for its square (the
  // convention of the first measurements, docs/length.md).
  pixel_squares,
  // The boundary points are refined to the grey-level edge (subpixel_edge.h)
  // and lie on the outline itself: no extent is added.
  subpixel,
};

// "pixel-squares", "subpixel".
const char* to_string(BoundaryModel model);
// Throws std::invalid_argument naming the accepted values.
BoundaryModel parse_boundary_model(const std::string& name);

struct PlaneOutline {
  std::vector<cv::Point2d> points;  // boundary points in contour order, plane units (px or mm)
  // Each point p stands for the parallelogram p + cell * [-1/2, 1/2]^2: the
  // columns are the images of one pixel's x and y edges (identity in image
  // pixels, the Jacobian J at the kernel through a calibration, zero for a
  // sub-pixel boundary whose points lie on the outline).
  cv::Matx22d cell = cv::Matx22d::zeros();
  cv::Point2d centroid;                          // region centroid, plane units
  cv::Matx22d covariance = cv::Matx22d::zeros(); // region second central moments per unit area, plane units^2
  double centroid_tolerance = 0.5;               // half a pixel in plane units (LONGESTCENTROIDCHORD)
  // Back to image pixels (for the overlay): the local inverse Jacobian at the
  // centroid, exact for an affine mapping, second order in the distance from
  // the centroid otherwise (under 1e-3 px over a kernel for lens distortion).
  cv::Point2d centroid_px;
  cv::Matx22d px_per_unit = cv::Matx22d::eye();

  // The extent of one point's cell along a unit direction d:
  // |d . cell e_x| + |d . cell e_y| (|cos| + |sin| for a pixel square).
  double cell_extent_along(cv::Point2d unit_direction) const;
  cv::Point2d to_image_px(cv::Point2d plane_point) const {
    return centroid_px + px_per_unit * (plane_point - centroid);
  }
};

// The boundary pixels of contour as pixel squares, in image pixels, with the
// moments of the filled region's pixel squares (the pixels' covariance plus
// 1/12, a unit square's variance). region_mask (CV_8UC1, non-zero inside)
// holds the filled object, its pixel (0, 0) at image position region_origin
// (fill_contour_region in principal_axis.h). Throws std::invalid_argument for
// an empty contour or a mask with no pixel.
PlaneOutline pixel_square_outline(ContourView contour, const cv::Mat& region_mask, cv::Point region_origin);
// The same with the region filled here.
PlaneOutline pixel_square_outline(ContourView contour);
// Only the points and cells (no region moments: centroid, covariance left
// zero), for the definitions that use none (chords, calipers, boxes).
PlaneOutline pixel_square_points(ContourView contour);

// A pixel-square outline (in image pixels) mapped to millimetres: each point
// through calibration.to_mm, the cells and the covariance through the
// Jacobian J at the centroid (cell = J, covariance J S J^T), which is exact
// for an affine mapping.
PlaneOutline to_millimetres(const PlaneOutline& outline_px, const Calibration& calibration);

// A closed polygon of points on the outline (a sub-pixel boundary, image
// pixels): cell zero, moments of the polygon's area (Green's theorem).
// Throws std::invalid_argument for fewer than 3 points or a polygon of no area.
PlaneOutline edge_outline(const std::vector<cv::Point2d>& edge_px);
// The same mapped to millimetres: each point through calibration.to_mm, the
// moments those of the mapped polygon.
PlaneOutline edge_outline(const std::vector<cv::Point2d>& edge_px, const Calibration& calibration);

}  // namespace rice
