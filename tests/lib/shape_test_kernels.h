// Outlines for the shape-classifier tests, in mm: whole kernels are ellipses,
// broken ones ellipses cut straight across (sharp corners), the two classes
// told apart by construction.
#pragma once

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace shape_test {

// Ellipse of half-axes a, b, rotated by angle, cut at x = cut * a (cut >= 1: whole).
inline std::vector<cv::Point2d> kernel_outline(double a, double b, double cut, double angle) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * M_PI * i / 360;
    double x = a * std::cos(t), y = b * std::sin(t);
    if (x > cut * a) x = cut * a;
    p.emplace_back(std::cos(angle) * x - std::sin(angle) * y, std::sin(angle) * x + std::cos(angle) * y);
  }
  return p;
}

}  // namespace shape_test
