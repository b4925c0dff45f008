#include "length/perimeter.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analytic_shapes.h"

using namespace rice;
using namespace rice_test_shapes;

TEST(Perimeter, AlignedBlockByTheEstimatorsWeights) {
  // 30 x 10 block: 2 (29 + 9) axial steps and 4 turns, plus pi.
  cv::Mat m = cv::Mat::zeros(30, 50, CV_8UC1);
  cv::rectangle(m, cv::Rect(5, 5, 30, 10), cv::Scalar(255), cv::FILLED);
  EXPECT_NEAR(perimeter_px(outer_contour(m)), 0.980 * 76 - 0.091 * 4 + kPi, 1e-9);
}

class EllipsePerimeter : public ::testing::TestWithParam<double> {};

TEST_P(EllipsePerimeter, WithinTwoPercentOfRamanujan) {
  // Vossepoel and Smeulders report about 1 % error on digitised curves of this
  // size; 2 % leaves room for the half-pixel offset model.
  const double a = 39.6, b = 12.1;
  const Contour c = outer_contour(ellipse_mask(cv::Size(120, 120), 60.2, 59.7, a, b, GetParam()));
  EXPECT_NEAR(perimeter_px(c), ellipse_perimeter(a, b), 0.02 * ellipse_perimeter(a, b));
}

INSTANTIATE_TEST_SUITE_P(Angles, EllipsePerimeter, ::testing::Values(0.0, 20.0, 45.0, 67.0, 90.0));

class RectanglePerimeter : public ::testing::TestWithParam<double> {};

TEST_P(RectanglePerimeter, WithinThreePercent) {
  // Straight edges at any angle: the estimator's axial weight 0.980 is 2 %
  // short on an axis-aligned edge, and the four corners add their own error.
  const double length = 79.3, width = 24.6;
  const Contour c = outer_contour(rectangle_mask(cv::Size(140, 140), 70.3, 69.8, length, width, GetParam()));
  EXPECT_NEAR(perimeter_px(c), 2 * (length + width), 0.03 * 2 * (length + width));
}

INSTANTIATE_TEST_SUITE_P(Angles, RectanglePerimeter, ::testing::Values(0.0, 10.0, 30.0, 45.0, 80.0));

TEST(Perimeter, PolygonVerticesAreMeasuredAsThePolygon) {
  const Contour square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_NEAR(perimeter_px(square), 40.0 + kPi, 1e-12);
}

TEST(Perimeter, EmptyContourThrows) { EXPECT_THROW(perimeter_px(Contour{}), std::invalid_argument); }

TEST(PolygonPerimeter, SumsTheClosedPolygonsSides) {
  // Sides worked out by hand: 3 + 4 + 3 + 4, and a 3-4-5 triangle.
  EXPECT_NEAR(polygon_perimeter({{10.5, 20.25}, {13.5, 20.25}, {13.5, 24.25}, {10.5, 24.25}}), 14.0, 1e-5);
  EXPECT_NEAR(polygon_perimeter({{0, 0}, {3, 0}, {0, 4}}), 12.0, 1e-5);
  EXPECT_NEAR(polygon_perimeter({{1, 1}}), 0.0, 1e-12);
  EXPECT_THROW(polygon_perimeter({}), std::invalid_argument);
}
