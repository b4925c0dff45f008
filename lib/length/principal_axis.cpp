#include "principal_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "plane_outline.h"

namespace rice {

namespace {

cv::Mat contour_as_mat(ContourView contour) {
  // drawContours only reads the points.
  return cv::Mat(static_cast<int>(contour.size), 1, CV_32SC2, const_cast<cv::Point*>(contour.points));
}

}  // namespace

cv::Mat fill_contour_region(ContourView contour, int padding, cv::Point* origin) {
  if (contour.empty()) throw std::invalid_argument("fill_contour_region: contour is empty");
  if (padding < 0) throw std::invalid_argument("fill_contour_region: padding must be >= 0");
  int x_min = contour[0].x, x_max = contour[0].x, y_min = contour[0].y, y_max = contour[0].y;
  bool unit_steps = true;
  for (size_t i = 0; i < contour.size; ++i) {
    const cv::Point& p = contour[i];
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
    const cv::Point& next = contour[i + 1 < contour.size ? i + 1 : 0];
    if (std::abs(next.x - p.x) > 1 || std::abs(next.y - p.y) > 1) unit_steps = false;
  }
  const cv::Point mask_origin(x_min - padding, y_min - padding);
  cv::Mat mask = cv::Mat::zeros(y_max - y_min + 1 + 2 * padding, x_max - x_min + 1 + 2 * padding, CV_8UC1);
  if (origin != nullptr) *origin = mask_origin;

  if (!unit_steps) {
    // Not a pixel-by-pixel trace (e.g. CHAIN_APPROX_SIMPLE vertices): let
    // OpenCV rasterise the polygon's edges and interior.
    const std::vector<cv::Mat> contours{contour_as_mat(contour)};
    cv::drawContours(mask, contours, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                     -mask_origin);
    return mask;
  }

  // The trace's pixels plus the pixel centres inside the closed polygon
  // through them (nonzero winding), which is the 8-connected object with its
  // holes filled: the same pixels cv::drawContours(FILLED) gives, about four
  // times faster. With unit steps no pixel centre other than a vertex lies on
  // the polygon, so ray casting along each row is exact: an edge between rows
  // y and y + 1 crosses row y (half-open rule) at its row-y end, +1 going
  // down and -1 going up; centres strictly between two crossings are inside
  // where the running sum of the crossings to their left is non-zero.
  const int rows = y_max - y_min + 1;
  std::vector<int> row_start(rows + 1, 0);
  for (size_t i = 0; i < contour.size; ++i) {
    const cv::Point& a = contour[i];
    const cv::Point& b = contour[i + 1 < contour.size ? i + 1 : 0];
    if (a.y != b.y) ++row_start[std::min(a.y, b.y) - y_min + 1];
  }
  for (int r = 0; r < rows; ++r) row_start[r + 1] += row_start[r];
  struct Crossing {
    int x;
    int sign;
  };
  std::vector<Crossing> crossings(static_cast<size_t>(row_start[rows]));
  std::vector<int> row_fill(row_start.begin(), row_start.end() - 1);
  for (size_t i = 0; i < contour.size; ++i) {
    const cv::Point& a = contour[i];
    const cv::Point& b = contour[i + 1 < contour.size ? i + 1 : 0];
    if (a.y == b.y) continue;
    const bool down = a.y < b.y;
    const int row = (down ? a.y : b.y) - y_min;
    crossings[static_cast<size_t>(row_fill[row]++)] = {down ? a.x : b.x, down ? 1 : -1};
  }
  for (int r = 0; r < rows; ++r) {
    if (row_start[r + 1] - row_start[r] < 2) continue;  // nothing to fill; and no c + 1 on an empty vector's null data()
    Crossing* first = crossings.data() + row_start[r];
    Crossing* last = crossings.data() + row_start[r + 1];
    std::sort(first, last, [](const Crossing& u, const Crossing& v) { return u.x < v.x; });
    uint8_t* row = mask.ptr<uint8_t>(r + padding) + padding - x_min;
    int winding = 0;
    for (Crossing* c = first; c + 1 < last; ++c) {
      winding += c->sign;
      if (winding != 0 && c[1].x > c->x + 1) {
        std::fill(row + c->x + 1, row + c[1].x, static_cast<uint8_t>(255));
      }
    }
  }
  for (const cv::Point& p : contour) mask.at<uint8_t>(p.y - mask_origin.y, p.x - mask_origin.x) = 255;
  return mask;
}

AxisMeasure parallel_principal_axis(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("parallel_principal_axis: contour is empty");
  return parallel_principal_axis(pixel_square_outline(contour));
}

AxisMeasure parallel_principal_axis(ContourView contour, const cv::Mat& region_mask, cv::Point region_origin) {
  if (contour.empty()) throw std::invalid_argument("parallel_principal_axis: contour is empty");
  return parallel_principal_axis(pixel_square_outline(contour, region_mask, region_origin));
}

AxisMeasure parallel_principal_axis(const PlaneOutline& outline) {
  if (outline.points.empty()) throw std::invalid_argument("parallel_principal_axis: the outline has no point");
  const cv::Matx22d& c = outline.covariance;
  AxisMeasure measure;
  measure.centroid = outline.centroid;
  // Ellipse of inertia (§2.4): the major axis is the eigenvector of the
  // covariance with the larger eigenvalue.
  measure.angle_rad = 0.5 * std::atan2(2.0 * c(0, 1), c(0, 0) - c(1, 1));
  const double half_sum = 0.5 * (c(0, 0) + c(1, 1));
  const double half_difference = 0.5 * (c(0, 0) - c(1, 1));
  const double lambda_max = half_sum + std::hypot(half_difference, c(0, 1));
  measure.inertia_length = 4.0 * std::sqrt(std::max(0.0, lambda_max));
  const double cos_phi = std::cos(measure.angle_rad);
  const double sin_phi = std::sin(measure.angle_rad);

  // Eq. 2.21 on the boundary points, relative to the centroid for precision.
  double along_min = std::numeric_limits<double>::infinity();
  double along_max = -along_min;
  double across_min = along_min;
  double across_max = -along_min;
  for (const cv::Point2d& point : outline.points) {
    const double dx = point.x - measure.centroid.x;
    const double dy = point.y - measure.centroid.y;
    const double along = dx * cos_phi + dy * sin_phi;
    const double across = -dx * sin_phi + dy * cos_phi;
    along_min = std::min(along_min, along);
    along_max = std::max(along_max, along);
    across_min = std::min(across_min, across);
    across_max = std::max(across_max, across);
  }
  // Eq. 2.22 plus one cell's extent along the axis (the same for the minor
  // axis): |cos phi| + |sin phi| for a pixel square, 0 on a sub-pixel boundary.
  const cv::Point2d axis(cos_phi, sin_phi);
  const double along_extent = outline.cell_extent_along(axis);
  const double across_extent = outline.cell_extent_along(cv::Point2d(-sin_phi, cos_phi));
  measure.length = along_max - along_min + along_extent;
  measure.width = across_max - across_min + across_extent;
  measure.length_end0 = measure.centroid + (along_min - 0.5 * along_extent) * axis;
  measure.length_end1 = measure.centroid + (along_max + 0.5 * along_extent) * axis;
  return measure;
}

}  // namespace rice
