#include <gtest/gtest.h>

#include <cmath>

#include "segment/global_threshold.h"

namespace {

using rice::Histogram256;

Histogram256 two_spikes(int a, uint32_t count_a, int b, uint32_t count_b) {
  Histogram256 h{};
  h[a] = count_a;
  h[b] = count_b;
  return h;
}

// Counts of a mixture of two Gaussians (share, mean, sd), scaled to n pixels.
Histogram256 mixture(double p1, double m1, double s1, double m2, double s2, double n) {
  Histogram256 h{};
  for (int i = 0; i < 256; ++i) {
    const double g1 = std::exp(-0.5 * (i - m1) * (i - m1) / (s1 * s1)) / (s1 * std::sqrt(2 * M_PI));
    const double g2 = std::exp(-0.5 * (i - m2) * (i - m2) / (s2 * s2)) / (s2 * std::sqrt(2 * M_PI));
    h[i] = static_cast<uint32_t>(std::lround(n * (p1 * g1 + (1 - p1) * g2)));
  }
  return h;
}

TEST(IntermeansThreshold, TwoSpikesSplitHalfwayWhateverTheirCounts) {
  EXPECT_EQ(rice::intermeans_threshold(two_spikes(20, 900, 200, 100)), 110);
  EXPECT_EQ(rice::intermeans_threshold(two_spikes(20, 10, 200, 100000)), 110);
  EXPECT_EQ(rice::intermeans_threshold(two_spikes(0, 5, 255, 5)), 127);
}

TEST(IntermeansThreshold, FixedPointOfTheClassMeans) {
  // Classes {10 (x3), 20 (x1)} and {100 (x2)} have means 12.5 and 100: midpoint 56.
  Histogram256 h{};
  h[10] = 3;
  h[20] = 1;
  h[100] = 2;
  EXPECT_EQ(rice::intermeans_threshold(h), 56);
}

TEST(IntermeansThreshold, NoSplitWithoutTwoLevels) {
  EXPECT_EQ(rice::intermeans_threshold(Histogram256{}), -1);
  Histogram256 h{};
  h[7] = 100;
  EXPECT_EQ(rice::intermeans_threshold(h), -1);
}

TEST(MinimumErrorThreshold, SitsWhereTheWeightedGaussiansCross) {
  // Background 80 % N(40, 8), foreground 20 % N(110, 20), overlapping so that
  // no bin between them is empty: the Bayes boundary solves
  // p1 N(t; 40, 8) = p2 N(t; 110, 20), found here by bisection.
  const double p1 = 0.8, m1 = 40, s1 = 8, m2 = 110, s2 = 20;
  auto diff = [&](double t) {
    return std::log(p1 / s1) - 0.5 * (t - m1) * (t - m1) / (s1 * s1) - std::log((1 - p1) / s2) +
           0.5 * (t - m2) * (t - m2) / (s2 * s2);
  };
  double lo = m1, hi = m2;
  for (int i = 0; i < 60; ++i) (diff(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double bayes = 0.5 * (lo + hi);
  const int t = rice::minimum_error_threshold(mixture(p1, m1, s1, m2, s2, 1e7));
  EXPECT_NEAR(t, bayes, 2.0) << "Bayes boundary " << bayes;
}

TEST(MinimumErrorThreshold, NoiseFreeTwoLevelsSplitInTheGap) {
  // Two spikes: every t in the gap has zero class spread (plus the 1/12 floor),
  // so J is flat for t in [20, 199] and the middle of that run is returned.
  EXPECT_EQ(rice::minimum_error_threshold(two_spikes(20, 900, 200, 100)), 109);
}

TEST(MinimumErrorThreshold, NoSplitWithoutTwoLevels) {
  EXPECT_EQ(rice::minimum_error_threshold(Histogram256{}), -1);
  Histogram256 h{};
  h[255] = 3;
  EXPECT_EQ(rice::minimum_error_threshold(h), -1);
}

}  // namespace
