#include "length/enclosing_box.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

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

// The sweep against the definition: every pair of vertices compared, the
// first pair in index order kept among equal distances.
LengthMeasure every_pair_diameter(const std::vector<cv::Point2d>& hull) {
  LengthMeasure m;
  m.end0 = m.end1 = hull[0];
  for (size_t i = 0; i < hull.size(); ++i)
    for (size_t j = i + 1; j < hull.size(); ++j) {
      const double d = cv::norm(hull[j] - hull[i]);
      if (d > m.length) {
        m.length = d;
        m.end0 = hull[i];
        m.end1 = hull[j];
      }
    }
  return m;
}

TEST(EnclosingBox, HullDiameterIsTheLargestPairDistanceOnRandomConvexPolygons) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
  std::uniform_int_distribution<int> count(1, 120);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<cv::Point2f> cloud(static_cast<size_t>(count(rng)));
    for (cv::Point2f& p : cloud) p = cv::Point2f(static_cast<float>(coordinate(rng)), static_cast<float>(coordinate(rng)));
    std::vector<cv::Point2f> hull_f;
    cv::convexHull(cloud, hull_f, trial % 2 == 0);  // both orientations
    std::vector<cv::Point2d> hull(hull_f.begin(), hull_f.end());
    const LengthMeasure sweep = hull_diameter(hull), every = every_pair_diameter(hull);
    ASSERT_EQ(sweep.length, every.length) << "trial " << trial << ", " << hull.size() << " vertices";
    EXPECT_EQ(sweep.end0, every.end0) << "trial " << trial;
    EXPECT_EQ(sweep.end1, every.end1) << "trial " << trial;
  }
}

TEST(EnclosingBox, HullDiameterOfPolygonsWithParallelAndEqualSides) {
  // A rectangle: both diagonals are equally long; the first pair in vertex order is kept.
  const std::vector<cv::Point2d> rectangle{{0, 0}, {30, 0}, {30, 10}, {0, 10}};
  const LengthMeasure r = hull_diameter(rectangle);
  EXPECT_DOUBLE_EQ(r.length, std::hypot(30.0, 10.0));
  EXPECT_EQ(r.end0, rectangle[0]);
  EXPECT_EQ(r.end1, rectangle[2]);
  // A regular 12-gon (many equal diameters, parallel opposite sides), clockwise.
  std::vector<cv::Point2d> polygon;
  for (int k = 0; k < 12; ++k) polygon.emplace_back(20.0 * std::cos(-k * CV_PI / 6), 20.0 * std::sin(-k * CV_PI / 6));
  EXPECT_EQ(hull_diameter(polygon).length, every_pair_diameter(polygon).length);
  EXPECT_NEAR(hull_diameter(polygon).length, 40.0, 1e-12);
  // Degenerate hulls: one point, two, three.
  EXPECT_EQ(hull_diameter({{3, 4}}).length, 0.0);
  EXPECT_DOUBLE_EQ(hull_diameter({{0, 0}, {3, 4}}).length, 5.0);
  EXPECT_DOUBLE_EQ(hull_diameter({{0, 0}, {3, 4}, {6, 0}}).length, 6.0);
  EXPECT_THROW(hull_diameter({}), std::invalid_argument);
}
