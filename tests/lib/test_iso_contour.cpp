#include <gtest/gtest.h>

#include <cmath>

#include "sim/iso_contour.h"
#include "sim/kernel_outline.h"
#include "core/math_constants.h"

namespace {

using rice::sim::iso_contours;
using rice::sim::largest_iso_contour;

using rice::kPi;

// A cone R - distance: its zero level is the circle of radius R; along the
// grid edges the distance is not linear, so the interpolated crossings sit
// within a few hundredths of a pixel of the circle.
cv::Mat cone(double cx, double cy, double radius, int size) {
  cv::Mat f(size, size, CV_32F);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) f.at<float>(y, x) = float(radius - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
  return f;
}

TEST(IsoContour, CircleOfAConeLiesOnTheCircle) {
  const std::vector<cv::Point2d> c = largest_iso_contour(cone(30.3, 29.7, 20.0, 64), 0.0);
  ASSERT_GT(c.size(), 100u);
  for (const auto& p : c) EXPECT_NEAR(std::hypot(p.x - 30.3, p.y - 29.7), 20.0, 0.02);
  EXPECT_NEAR(rice::sim::polygon_area(c), kPi * 400.0, 0.005 * kPi * 400.0);
}

TEST(IsoContour, StraightEdgeOfABinaryStepIsHalfwayBetweenCentres) {
  cv::Mat f = cv::Mat::zeros(10, 10, CV_8U);
  f(cv::Rect(2, 3, 4, 5)).setTo(200);  // pixels 2..5 x 3..7, centres at +0.5
  const std::vector<cv::Point2d> c = largest_iso_contour(f, 100.0);
  double x_min = 1e9, x_max = -1e9;
  for (const auto& p : c) x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
  // Halfway between the centres 1.5 and 2.5, and 5.5 and 6.5: the pixel boundaries.
  EXPECT_DOUBLE_EQ(x_min, 2.0);
  EXPECT_DOUBLE_EQ(x_max, 6.0);
}

TEST(IsoContour, TwoBlobsGiveTwoContoursLargestFirst) {
  cv::Mat f = cv::Mat::zeros(20, 30, CV_32F);
  f(cv::Rect(2, 2, 3, 3)).setTo(1.0f);
  f(cv::Rect(10, 5, 8, 8)).setTo(1.0f);
  const auto all = iso_contours(f, 0.5);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(rice::sim::polygon_area(all[0]), 64.0, 2.0);  // corners cut: 4 x 0.5 px
  EXPECT_NEAR(rice::sim::polygon_area(all[1]), 9.0, 2.0);
}

TEST(IsoContour, FieldBelowLevelGivesNothing) {
  EXPECT_TRUE(largest_iso_contour(cv::Mat::zeros(5, 5, CV_32F), 0.5).empty());
  EXPECT_THROW(iso_contours(cv::Mat(), 0.5), std::invalid_argument);
}

}  // namespace
