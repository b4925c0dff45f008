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

TEST(TwoComponentFit, ABatchOfWidthsInBinsFitsAsEveryValueDoes) {
  // 25,000 widths, one population and a 70/30 blend: EM over 2,048 bins
  // against EM over every value (bins = 0).
  std::mt19937_64 rng(11);
  const std::vector<double> one = normal_sample(rng, 25000, 2.1, 0.12);
  std::vector<double> blend = normal_sample(rng, 17500, 2.0, 0.1);
  const std::vector<double> bold = normal_sample(rng, 7500, 2.8, 0.15);
  blend.insert(blend.end(), bold.begin(), bold.end());
  for (const std::vector<double>* sample : std::vector<const std::vector<double>*>{&one, &blend}) {
    const TwoComponentFit binned = fit_two_components(*sample);
    const TwoComponentFit exact = fit_two_components(*sample, 200, 0);
    EXPECT_EQ(binned.n, exact.n);
    EXPECT_NEAR(binned.ashman_d, exact.ashman_d, 1e-3);
    EXPECT_NEAR(binned.weight_low, exact.weight_low, 1e-3);
    EXPECT_NEAR(binned.mean_low, exact.mean_low, 1e-4);
    EXPECT_NEAR(binned.mean_high, exact.mean_high, 1e-4);
    EXPECT_NEAR(binned.sd_low, exact.sd_low, 1e-4);
    EXPECT_NEAR(binned.sd_high, exact.sd_high, 1e-4);
  }
}

TEST(TwoComponentFit, SmallSamplesRunOverEveryValue) {
  // Up to 2 x bins values nothing is binned: the same fit bit for bit.
  std::mt19937_64 rng(12);
  const std::vector<double> v = normal_sample(rng, 4000, 2.0, 0.1);
  const TwoComponentFit a = fit_two_components(v), b = fit_two_components(v, 200, 0);
  EXPECT_EQ(a.ashman_d, b.ashman_d);
  EXPECT_EQ(a.weight_low, b.weight_low);
  EXPECT_EQ(a.mean_low, b.mean_low);
}
