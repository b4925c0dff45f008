#include "principal_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace rice {

namespace {

cv::Mat contour_as_mat(ContourView contour) {
  // drawContours only reads the points.
  return cv::Mat(static_cast<int>(contour.size), 1, CV_32SC2, const_cast<cv::Point*>(contour.points));
}

// Pixel count and second central moments of the non-zero pixels of a mask,
// in the mask's coordinates. Integer sums per row (exact) then double;
// several times faster than cv::moments on kernel-sized masks.
struct PixelMoments {
  double count = 0.0;
  double mean_x = 0.0;
  double mean_y = 0.0;
  double mu20 = 0.0;
  double mu11 = 0.0;
  double mu02 = 0.0;
};

PixelMoments pixel_moments(const cv::Mat& mask) {
  int64_t n = 0, sum_x = 0, sum_y = 0, sum_xx = 0, sum_xy = 0, sum_yy = 0;
  const int width = mask.cols;
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* row = mask.ptr<uint8_t>(y);
    int64_t row_n = 0, row_x = 0, row_xx = 0;
    if (width <= 1024) {
      // 32-bit sums vectorise; x^2 summed over a row stays below 1024^3 / 3 < 2^31.
      int32_t n32 = 0, x32 = 0, xx32 = 0;
      for (int x = 0; x < width; ++x) {
        const bool inside = row[x] != 0;
        n32 += inside ? 1 : 0;
        x32 += inside ? x : 0;
        xx32 += inside ? x * x : 0;
      }
      row_n = n32;
      row_x = x32;
      row_xx = xx32;
    } else {
      for (int x = 0; x < width; ++x) {
        if (row[x] == 0) continue;
        ++row_n;
        row_x += x;
        row_xx += static_cast<int64_t>(x) * x;
      }
    }
    n += row_n;
    sum_x += row_x;
    sum_xx += row_xx;
    sum_y += row_n * y;
    sum_xy += row_x * y;
    sum_yy += row_n * y * y;
  }
  PixelMoments m;
  if (n == 0) return m;
  m.count = static_cast<double>(n);
  m.mean_x = sum_x / m.count;
  m.mean_y = sum_y / m.count;
  m.mu20 = sum_xx - m.mean_x * sum_x;
  m.mu11 = sum_xy - m.mean_x * sum_y;
  m.mu02 = sum_yy - m.mean_y * sum_y;
  return m;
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
    const cv::Point& next = contour[(i + 1) % contour.size];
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
    const cv::Point& b = contour[(i + 1) % contour.size];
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
    const cv::Point& b = contour[(i + 1) % contour.size];
    if (a.y == b.y) continue;
    const bool down = a.y < b.y;
    const int row = (down ? a.y : b.y) - y_min;
    crossings[static_cast<size_t>(row_fill[row]++)] = {down ? a.x : b.x, down ? 1 : -1};
  }
  for (int r = 0; r < rows; ++r) {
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
  const PixelMoments moments = pixel_moments(region_mask);
  if (moments.count <= 0.0) {
    throw std::invalid_argument("parallel_principal_axis: region_mask holds no pixel of the object");
  }

  AxisMeasure measure;
  measure.centroid = cv::Point2d(region_origin.x + moments.mean_x, region_origin.y + moments.mean_y);
  // Ellipse of inertia (§2.4): the major axis is the eigenvector of the
  // covariance with the larger eigenvalue.
  measure.angle_rad = 0.5 * std::atan2(2.0 * moments.mu11, moments.mu20 - moments.mu02);
  const double half_sum = 0.5 * (moments.mu20 + moments.mu02);
  const double half_difference = 0.5 * (moments.mu20 - moments.mu02);
  const double lambda_max = half_sum + std::hypot(half_difference, moments.mu11);
  constexpr double kUnitSquareVariance = 1.0 / 12.0;
  measure.inertia_length = 4.0 * std::sqrt(lambda_max / moments.count + kUnitSquareVariance);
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
