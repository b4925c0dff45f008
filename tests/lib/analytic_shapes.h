// Test helper: analytic shapes rasterised exactly (a pixel is in when its
// centre is inside the shape) and the outer contour of the result.
#pragma once

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/object.h"
#include "core/math_constants.h"

namespace rice_test_shapes {

using rice::kPi;

// Ellipse of semi-axes a >= b centred at (cx, cy), its a axis at angle_deg
// from +x towards +y.
inline cv::Mat ellipse_mask(cv::Size size, double cx, double cy, double a, double b, double angle_deg) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  const double c = std::cos(angle_deg * kPi / 180.0);
  const double s = std::sin(angle_deg * kPi / 180.0);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = ((x - cx) * c + (y - cy) * s) / a;
      const double v = (-(x - cx) * s + (y - cy) * c) / b;
      if (u * u + v * v <= 1.0) mask.at<uint8_t>(y, x) = 255;
    }
  }
  return mask;
}

// Rectangle of sides length x width centred at (cx, cy), its length side at angle_deg.
inline cv::Mat rectangle_mask(cv::Size size, double cx, double cy, double length, double width, double angle_deg) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  const double c = std::cos(angle_deg * kPi / 180.0);
  const double s = std::sin(angle_deg * kPi / 180.0);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = (x - cx) * c + (y - cy) * s;
      const double v = -(x - cx) * s + (y - cy) * c;
      if (std::abs(u) <= 0.5 * length && std::abs(v) <= 0.5 * width) mask.at<uint8_t>(y, x) = 255;
    }
  }
  return mask;
}

// The outer contour (8-connected, every boundary pixel) of the largest object.
inline rice::Contour outer_contour(const cv::Mat& binary) {
  std::vector<rice::Contour> contours;
  cv::findContours(binary.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (cv::contourArea(contours[i]) > cv::contourArea(contours[best])) best = i;
  return contours.empty() ? rice::Contour{} : contours[best];
}

// Ramanujan's second approximation of an ellipse's perimeter (relative error
// below 1e-9 for b/a >= 0.3).
inline double ellipse_perimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return kPi * (a + b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
}

}  // namespace rice_test_shapes
