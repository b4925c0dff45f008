#include "shape/contour_signature.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {
std::vector<cv::Point2d> circle(double r, int n, cv::Point2d c = {0, 0}) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(c.x + r * std::cos(2 * M_PI * i / n), c.y + r * std::sin(2 * M_PI * i / n));
  return p;
}
}  // namespace

TEST(ContourSignature, CircleGivesAFlatCurve) {
  const auto ccdc = centroid_contour_distance(circle(2.0, 720, {5, 7}), 16);
  ASSERT_EQ(ccdc.size(), 16u);
  for (double v : ccdc) EXPECT_NEAR(v, 1.0 / 16, 1e-6);
}

// Rectangle 4 x 2 traced by its corners: 12 samples one mm apart from the
// start corner (2, -1); distances from the centre worked out by hand.
TEST(ContourSignature, RectangleByHand) {
  const auto ccdc = centroid_contour_distance({{2, -1}, {2, 1}, {-2, 1}, {-2, -1}}, 12);
  const double s5 = std::sqrt(5.0), s2 = std::sqrt(2.0);
  const double d[] = {s5, 2, s5, s2, 1, s2, s5, 2, s5, s2, 1, s2};
  const double sum = 4 * s5 + 4 * s2 + 6;
  ASSERT_EQ(ccdc.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(ccdc[i], d[i] / sum, 1e-12) << i;
}

TEST(ContourSignature, InvariantToScaleRotationTranslationAndTracing) {
  const std::vector<cv::Point2d> kite = {{3, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const auto base = centroid_contour_distance(kite, 16);
  std::vector<cv::Point2d> moved;
  const double a = 1.1;
  for (auto it = kite.rbegin(); it != kite.rend(); ++it)
    moved.emplace_back(3 * (std::cos(a) * it->x - std::sin(a) * it->y) + 4, 3 * (std::sin(a) * it->x + std::cos(a) * it->y) - 2);
  const auto other = centroid_contour_distance(moved, 16);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(other[i], base[i], 1e-9) << i;
  EXPECT_NEAR(std::accumulate(base.begin(), base.end(), 0.0), 1.0, 1e-12);
  // The start (3, 0) is 2.5 from the vertex mean (0.5, 0): the largest element.
  EXPECT_EQ(std::max_element(base.begin(), base.end()) - base.begin(), 0);
}

TEST(ContourSignature, AnyNumberOfElements) {
  EXPECT_EQ(centroid_contour_distance(circle(1, 50), 2).size(), 2u);
  EXPECT_EQ(centroid_contour_distance(circle(1, 50), 97).size(), 97u);
  EXPECT_THROW(centroid_contour_distance(circle(1, 50), 1), std::invalid_argument);
}

TEST(ContourSignature, VelocityIsTheCyclicFirstDifference) {
  const auto vel = contour_velocity({0.1, 0.2, 0.3, 0.4});
  ASSERT_EQ(vel.size(), 4u);
  EXPECT_NEAR(vel[0], 0.1, 1e-15);
  EXPECT_NEAR(vel[1], 0.1, 1e-15);
  EXPECT_NEAR(vel[2], 0.1, 1e-15);
  EXPECT_NEAR(vel[3], -0.3, 1e-15);
  EXPECT_THROW(contour_velocity({1.0}), std::invalid_argument);
}
