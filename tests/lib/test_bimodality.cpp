#include "stats/bimodality.h"

#include <random>

#include <gtest/gtest.h>

using namespace rice;

namespace {
std::vector<double> normal_sample(std::mt19937_64& rng, size_t n, double mean, double sd) {
  std::normal_distribution<double> d(mean, sd);
  std::vector<double> v(n);
  for (double& x : v) x = d(rng);
  return v;
}
}  // namespace

TEST(TwoComponentFit, RecoversTwoSeparatedPopulations) {
  // 700 at 2.0 +- 0.1 and 300 at 2.8 +- 0.15: D = sqrt(2) 0.8 / sqrt(0.01 + 0.0225) = 6.28.
  std::mt19937_64 rng(7);
  std::vector<double> v = normal_sample(rng, 700, 2.0, 0.1);
  const std::vector<double> b = normal_sample(rng, 300, 2.8, 0.15);
  v.insert(v.end(), b.begin(), b.end());
  const TwoComponentFit f = fit_two_components(v);
  EXPECT_EQ(f.n, 1000u);
  EXPECT_NEAR(f.mean_low, 2.0, 0.02);
  EXPECT_NEAR(f.mean_high, 2.8, 0.03);
  EXPECT_NEAR(f.sd_low, 0.1, 0.015);
  EXPECT_NEAR(f.weight_low, 0.7, 0.03);
  EXPECT_NEAR(f.minor_weight(), 0.3, 0.03);
  EXPECT_NEAR(f.ashman_d, 6.28, 0.5);
}

TEST(TwoComponentFit, OneNormalPopulationGivesASmallD) {
  // A single normal split in two by EM: the components overlap, D well under 2
  // (a hard split at the mean alone would give 2.65, hence EM and not a split).
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    std::mt19937_64 rng(seed);
    const TwoComponentFit f = fit_two_components(normal_sample(rng, 1000, 2.0, 0.1));
    EXPECT_LT(f.ashman_d, 2.0) << "seed " << seed;
  }
}

TEST(TwoComponentFit, TooFewOrConstantValuesGiveZero) {
  EXPECT_EQ(fit_two_components({1.0, 2.0, 3.0}).ashman_d, 0.0);
  EXPECT_EQ(fit_two_components({2.0, 2.0, 2.0, 2.0, 2.0}).ashman_d, 0.0);
}
