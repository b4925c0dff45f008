// approximate_angle_between against std::atan2 over every direction.
#include "core/approximate_angle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using rice::approximate_angle_between;
using rice::kApproximateAngleMaxError;

double library_angle(double ux, double uy, double vx, double vy) {
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
}

TEST(ApproximateAngle, WithinItsStatedErrorOfAtan2OverEveryAngleAndLength) {
  double worst = 0.0;
  const int steps = 400000;
  for (int i = 0; i <= steps; ++i) {
    // u at an angle of its own, v at u's angle plus one in [-pi, pi]: every octant of the reduction.
    const double theta = -rice::kPi + 2.0 * rice::kPi * i / steps;
    const double base = 0.37 * i;
    const double length = 1.0 + (i % 7);
    const double ux = std::cos(base), uy = std::sin(base);
    const double vx = length * std::cos(base + theta), vy = length * std::sin(base + theta);
    const double error = std::abs(approximate_angle_between(ux, uy, vx, vy) - library_angle(ux, uy, vx, vy));
    worst = std::max(worst, error);
  }
  std::printf("[ figures ] worst error %.3g rad\n", worst);
  EXPECT_LT(worst, 0.1 * kApproximateAngleMaxError);  // the stated error keeps a tenfold margin
}

TEST(ApproximateAngle, ExactWhereTheAngleIsKnown) {
  EXPECT_NEAR(approximate_angle_between(1, 0, 1, 0), 0.0, 1e-12);
  EXPECT_NEAR(approximate_angle_between(1, 0, 0, 1), 0.5 * rice::kPi, 1e-12);
  EXPECT_NEAR(approximate_angle_between(1, 0, 0, -1), 0.5 * rice::kPi, 1e-12);
  EXPECT_NEAR(approximate_angle_between(1, 0, -1, 0), rice::kPi, 1e-12);
  EXPECT_NEAR(approximate_angle_between(1, 1, -1, 1), 0.5 * rice::kPi, 1e-12);
  EXPECT_NEAR(approximate_angle_between(2, 0, 1, 1), 0.25 * rice::kPi, 1e-7);  // t = 1: the polynomial's largest error
}

TEST(ApproximateAngle, NotANumberForAZeroVector) {
  EXPECT_TRUE(std::isnan(approximate_angle_between(0, 0, 1, 0)));
  EXPECT_TRUE(std::isnan(approximate_angle_between(1, 0, 0, 0)));
}

}  // namespace
