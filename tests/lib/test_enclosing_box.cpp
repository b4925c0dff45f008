#include "length/enclosing_box.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analytic_shapes.h"

using namespace rice;
using namespace rice_test_shapes;

TEST(EnclosingBox, SinglePixelHullIsItsSquare) {
  const std::vector<cv::Point2d> hull = pixel_square_hull(Contour{{4, 7}});
  ASSERT_EQ(hull.size(), 4u);
  for (const cv::Point2d& p : hull) {
    EXPECT_DOUBLE_EQ(std::abs(p.x - 4.0), 0.5);
    EXPECT_DOUBLE_EQ(std::abs(p.y - 7.0), 0.5);
  }
}

TEST(EnclosingBox, TallBlockExactValues) {
  cv::Mat m = cv::Mat::zeros(60, 40, CV_8UC1);
  cv::rectangle(m, cv::Rect(5, 5, 12, 41), cv::Scalar(255), cv::FILLED);
  const Contour c = outer_contour(m);
  EXPECT_NEAR(rotating_calipers(c).length, std::hypot(12.0, 41.0), 1e-5);
  const LengthMeasure box = bounding_box(c);
  EXPECT_DOUBLE_EQ(box.length, 41.0);
  EXPECT_DOUBLE_EQ(box.end0.x, 5 - 0.5 + 6.0);  // the box's middle line, x = 10.5
  EXPECT_DOUBLE_EQ(box.end0.y, 4.5);
  EXPECT_DOUBLE_EQ(box.end1.y, 45.5);
  EXPECT_NEAR(minimum_bounding_box(c).length, 41.0, 1e-4);
}

TEST(EnclosingBox, SquareAt45DegreesBoxIsItsDiagonalMinimumBoxItsSide) {
  const double side = 40.0;
  const Contour c = outer_contour(rectangle_mask(cv::Size(90, 90), 45.3, 44.8, side, side, 45.0));
  // Quantisation: within 1.5 px (see test_length_measure.cpp).
  EXPECT_NEAR(bounding_box(c).length, side * std::sqrt(2.0), 1.5);
  EXPECT_NEAR(minimum_bounding_box(c).length, side, 1.5);
  EXPECT_NEAR(rotating_calipers(c).length, side * std::sqrt(2.0), 1.5);
}

TEST(EnclosingBox, EmptyContourThrows) {
  EXPECT_THROW(pixel_square_hull(Contour{}), std::invalid_argument);
  EXPECT_THROW(rotating_calipers(Contour{}), std::invalid_argument);
  EXPECT_THROW(bounding_box(Contour{}), std::invalid_argument);
  EXPECT_THROW(minimum_bounding_box(Contour{}), std::invalid_argument);
}
