// Shared by the length tests that measure through a calibration: an exact
// affine image-to-plane mapping and the boundary of a pixel rectangle.
#pragma once

#include <opencv2/core.hpp>

#include "calib/calibration.h"
#include "core/object.h"

namespace rice_test {

// Boundary pixels of a filled axis-aligned w x h rectangle, traced clockwise.
inline rice::Contour rectangle_boundary(int x0, int y0, int w, int h) {
  rice::Contour c;
  for (int x = x0; x < x0 + w; ++x) c.emplace_back(x, y0);
  for (int y = y0 + 1; y < y0 + h; ++y) c.emplace_back(x0 + w - 1, y);
  for (int x = x0 + w - 2; x >= x0; --x) c.emplace_back(x, y0 + h - 1);
  for (int y = y0 + h - 2; y > y0; --y) c.emplace_back(x0, y);
  return c;
}

// mm = A px + b.
class AffineModel final : public rice::PlaneModel {
 public:
  AffineModel(cv::Matx22d a, cv::Point2d b) : a_(a), b_(b) {}
  rice::CalibrationMethod method() const override { return rice::CalibrationMethod::prm; }
  cv::Point2d to_mm(cv::Point2d px) const override { return a_ * px + b_; }
  cv::Matx22d jacobian(cv::Point2d) const override { return a_; }

 private:
  cv::Matx22d a_;
  cv::Point2d b_;
};

}  // namespace rice_test
