#include "stats/wilson_interval.h"

#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(WilsonInterval, ZeroOfFiftyHasARealUpperBound) {
  // By hand, z = 1.96, z^2 = 3.8416, n = 50, p = 0:
  // centre = (z^2 / 2n) / (1 + z^2 / n) = 0.038416 / 1.076832 = 0.035675,
  // spread = z / (1 + z^2/n) * sqrt(z^2 / 4n^2) = 1.820154 * 0.0196 = 0.035675,
  // so [0, 0.071350]: the upper bound is z^2 / (n + z^2) = 3.8416 / 53.8416 = 7.13 %.
  const WilsonInterval w = wilson_interval(0.0, 50.0);
  EXPECT_EQ(w.low, 0.0);
  EXPECT_NEAR(w.high, 0.07135, 0.00002);
  EXPECT_NEAR(w.half_width(), 0.035675, 0.00002);
}

TEST(WilsonInterval, AllOfFiftyMirrorsZeroOfFifty) {
  const WilsonInterval w = wilson_interval(1.0, 50.0);
  EXPECT_EQ(w.high, 1.0);
  EXPECT_NEAR(w.low, 1.0 - 0.07135, 0.00002);
}

TEST(WilsonInterval, TenOfAHundredByHand) {
  // centre = (0.1 + 0.019208) / 1.038416 = 0.114800; spread = 1.887492 * sqrt(0.0009 + 0.00009604) = 0.059576.
  const WilsonInterval w = wilson_interval(0.1, 100.0);
  EXPECT_NEAR(w.low, 0.055224, 0.00002);
  EXPECT_NEAR(w.high, 0.174376, 0.00002);
}

TEST(WilsonInterval, ApproachesTheNormalIntervalForLargeSamples) {
  // n = 25,000 at 20 %: 1.96 sqrt(0.16 / 25000) = 0.004958.
  EXPECT_NEAR(wilson_interval(0.2, 25000.0).half_width(), 0.004958, 0.00001);
}

TEST(WilsonInterval, ModelTermWidensEachSideInQuadrature) {
  // Sides 0.03 below and 0.04 above p = 0.2, model se 0.01: 1.96 * 0.01 = 0.0196;
  // sqrt(0.03^2 + 0.0196^2) = 0.035835, sqrt(0.04^2 + 0.0196^2) = 0.044544.
  const WilsonInterval w = widen_in_quadrature({0.17, 0.24}, 0.2, 0.01);
  EXPECT_NEAR(w.low, 0.2 - 0.035835, 1e-6);
  EXPECT_NEAR(w.high, 0.2 + 0.044544, 1e-6);
  // At 0 the lower side stays at 0.
  EXPECT_EQ(widen_in_quadrature({0.0, 0.07}, 0.0, 0.01).low, 0.0);
}

TEST(WilsonInterval, RejectsNonsense) {
  EXPECT_THROW(wilson_interval(0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1.5, 10.0), std::invalid_argument);
}
