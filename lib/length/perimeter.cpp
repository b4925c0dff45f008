#include "perimeter.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include "core/math_constants.h"

namespace rice {

namespace {
// Vossepoel & Smeulders (1982), "Vector code probability and metrication
// error in the representation of straight lines of finite length".
constexpr double kAxialStep = 0.980;
constexpr double kDiagonalStep = 1.406;
constexpr double kCorner = -0.091;
}  // namespace

double perimeter_px(ContourView contour) { return perimeter(contour, cv::Matx22d::eye()); }

double perimeter(ContourView contour, const cv::Matx22d& cell) {
  if (contour.empty()) throw std::invalid_argument("perimeter: contour is empty");
  const size_t n = contour.size;
  // A step s of the chain is |cell s| long in the plane; the corner and
  // half-pixel terms scale with the cell's mean size sqrt|det cell|.
  const auto mapped_length = [&cell](cv::Point step) {
    const cv::Vec2d v = cell * cv::Vec2d(step.x, step.y);
    return std::hypot(v[0], v[1]);
  };
  const double mean_scale = std::sqrt(std::abs(cv::determinant(cell)));
  bool unit_steps = true;
  for (size_t i = 0; i < n && unit_steps; ++i) {
    const cv::Point d = contour[(i + 1) % n] - contour[i];
    if (std::abs(d.x) > 1 || std::abs(d.y) > 1) unit_steps = false;
  }
  if (!unit_steps) {
    double length = 0.0;
    for (size_t i = 0; i < n; ++i) length += mapped_length(contour[(i + 1) % n] - contour[i]);
    return length + kPi * mean_scale;
  }
  double steps = 0.0;
  int corners = 0;
  cv::Point previous = contour[0] - contour[n - 1];
  for (size_t i = 0; i < n; ++i) {
    const cv::Point step = contour[(i + 1) % n] - contour[i];
    if (step.x == 0 && step.y == 0) continue;  // a repeated point (a single-pixel trace)
    // 0.980 per unit axial step, 1.406 per sqrt(2) diagonal step, each scaled by its mapped length.
    steps += (step.x == 0 || step.y == 0) ? kAxialStep * mapped_length(step)
                                          : kDiagonalStep / std::sqrt(2.0) * mapped_length(step);
    if (step != previous) ++corners;
    previous = step;
  }
  return steps + (kCorner * corners + kPi) * mean_scale;
}

double polygon_perimeter(const std::vector<cv::Point2d>& polygon) {
  if (polygon.empty()) throw std::invalid_argument("polygon_perimeter: polygon is empty");
  // cv::arcLength takes 32-bit points (about 1e-7 relative: far below a pixel).
  const std::vector<cv::Point2f> as_float(polygon.begin(), polygon.end());
  return cv::arcLength(as_float, /*closed=*/true);
}

}  // namespace rice
