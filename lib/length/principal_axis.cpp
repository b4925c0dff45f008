#include "principal_axis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace rice {

namespace {

cv::Mat contour_as_mat(ContourView contour) {
  // drawContours and boundingRect only read the points.
  return cv::Mat(static_cast<int>(contour.size), 1, CV_32SC2, const_cast<cv::Point*>(contour.points));
}

}  // namespace

cv::Mat fill_contour_region(ContourView contour, int padding, cv::Point* origin) {
  if (contour.empty()) throw std::invalid_argument("fill_contour_region: contour is empty");
  if (padding < 0) throw std::invalid_argument("fill_contour_region: padding must be >= 0");
  const std::vector<cv::Mat> contours{contour_as_mat(contour)};
  const cv::Rect bbox = cv::boundingRect(contours[0]);
  const cv::Point mask_origin(bbox.x - padding, bbox.y - padding);
  cv::Mat mask = cv::Mat::zeros(bbox.height + 2 * padding, bbox.width + 2 * padding, CV_8UC1);
  cv::drawContours(mask, contours, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                   -mask_origin);
  if (origin != nullptr) *origin = mask_origin;
  return mask;
}

AxisMeasure parallel_principal_axis(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("parallel_principal_axis: contour is empty");
  cv::Point origin;
  const cv::Mat mask = fill_contour_region(contour, 0, &origin);
  return parallel_principal_axis(contour, mask, origin);
}

AxisMeasure parallel_principal_axis(ContourView contour, const cv::Mat& region_mask,
                                    cv::Point region_origin) {
  if (contour.empty()) throw std::invalid_argument("parallel_principal_axis: contour is empty");
  if (region_mask.empty() || region_mask.type() != CV_8UC1) {
    throw std::invalid_argument("parallel_principal_axis: region_mask must be a non-empty CV_8UC1 mask");
  }
  const cv::Moments moments = cv::moments(region_mask, true);
  if (moments.m00 <= 0.0) {
    throw std::invalid_argument("parallel_principal_axis: region_mask holds no pixel of the object");
  }

  AxisMeasure measure;
  measure.centroid = cv::Point2d(region_origin.x + moments.m10 / moments.m00,
                                 region_origin.y + moments.m01 / moments.m00);
  // Ellipse of inertia (§2.4): the major axis is the eigenvector of the
  // covariance with the larger eigenvalue.
  measure.angle_rad = 0.5 * std::atan2(2.0 * moments.mu11, moments.mu20 - moments.mu02);
  const double cos_phi = std::cos(measure.angle_rad);
  const double sin_phi = std::sin(measure.angle_rad);

  // Eq. 2.21 on the boundary points, relative to the centroid for precision.
  double along_min = std::numeric_limits<double>::infinity();
  double along_max = -along_min;
  double across_min = along_min;
  double across_max = -along_min;
  for (const cv::Point& point : contour) {
    const double dx = point.x - measure.centroid.x;
    const double dy = point.y - measure.centroid.y;
    const double along = dx * cos_phi + dy * sin_phi;
    const double across = -dx * sin_phi + dy * cos_phi;
    along_min = std::min(along_min, along);
    along_max = std::max(along_max, along);
    across_min = std::min(across_min, across);
    across_max = std::max(across_max, across);
  }
  // Eq. 2.22 plus one pixel square's extent along the axis (the same for the minor axis).
  const double pixel_extent = std::abs(cos_phi) + std::abs(sin_phi);
  measure.length = along_max - along_min + pixel_extent;
  measure.width = across_max - across_min + pixel_extent;

  const cv::Point2d axis(cos_phi, sin_phi);
  measure.length_end0 = measure.centroid + (along_min - 0.5 * pixel_extent) * axis;
  measure.length_end1 = measure.centroid + (along_max + 0.5 * pixel_extent) * axis;
  return measure;
}

}  // namespace rice
