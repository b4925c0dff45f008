#include "perimeter.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rice {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Vossepoel & Smeulders (1982), "Vector code probability and metrication
// error in the representation of straight lines of finite length".
constexpr double kAxialStep = 0.980;
constexpr double kDiagonalStep = 1.406;
constexpr double kCorner = -0.091;
}  // namespace

double perimeter_px(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("perimeter_px: contour is empty");
  const size_t n = contour.size;
  bool unit_steps = true;
  for (size_t i = 0; i < n && unit_steps; ++i) {
    const cv::Point d = contour[(i + 1) % n] - contour[i];
    if (std::abs(d.x) > 1 || std::abs(d.y) > 1) unit_steps = false;
  }
  if (!unit_steps) {
    double length = 0.0;
    for (size_t i = 0; i < n; ++i) length += cv::norm(contour[(i + 1) % n] - contour[i]);
    return length + kPi;
  }
  int axial = 0, diagonal = 0, corners = 0;
  cv::Point previous = contour[0] - contour[n - 1];
  for (size_t i = 0; i < n; ++i) {
    const cv::Point step = contour[(i + 1) % n] - contour[i];
    if (step.x == 0 && step.y == 0) continue;  // a repeated point (a single-pixel trace)
    if (step.x == 0 || step.y == 0) {
      ++axial;
    } else {
      ++diagonal;
    }
    if (step != previous) ++corners;
    previous = step;
  }
  return kAxialStep * axial + kDiagonalStep * diagonal + kCorner * corners + kPi;
}

}  // namespace rice
