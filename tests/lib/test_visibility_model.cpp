#include "stats/visibility_model.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(VisibilityModel, FitRecoversALinearVisibility) {
  // Kernels of lengths 1..8 mm, each seen with probability 0.9 - 0.08 l.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> length(1.0, 8.0), u(0.0, 1.0);
  std::vector<VisibilitySample> samples;
  for (int i = 0; i < 200000; ++i) {
    const double l = length(rng);
    samples.push_back({l, u(rng) < 0.9 - 0.08 * l});
  }
  const VisibilityModel m = fit_visibility_model(samples, 0.25, 20);
  EXPECT_NEAR(m.intercept, 0.9, 0.01);
  EXPECT_NEAR(m.slope, -0.08, 0.002);
  EXPECT_NEAR(m.fitted_min_mm, 1.0, 0.25);
  EXPECT_NEAR(m.fitted_max_mm, 8.0, 0.25);
}

TEST(VisibilityModel, ClampsWhereExtrapolated) {
  VisibilityModel m;
  m.intercept = 1.2;
  m.slope = -0.2;
  m.min_probability = 0.05;
  EXPECT_DOUBLE_EQ(m.p_visible(0.0), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(2.0), 0.8);
  EXPECT_DOUBLE_EQ(m.p_visible(10.0), 0.05);
}

TEST(VisibilityModel, NeedsEnoughData) {
  EXPECT_THROW(fit_visibility_model({{1.0, true}, {2.0, false}}, 0.25, 20), std::invalid_argument);
  EXPECT_THROW(fit_visibility_model({}, 0.0, 1), std::invalid_argument);
}

TEST(VisibilityModel, FileRoundTrip) {
  const std::string path = testing::TempDir() + "visibility_test.yaml";
  VisibilityModel m;
  m.intercept = 0.95;
  m.slope = -0.05;
  m.source = "simulator, coverage 0.10";
  save_visibility_model(path, m);
  const VisibilityModel back = load_visibility_model(path);
  EXPECT_DOUBLE_EQ(back.intercept, 0.95);
  EXPECT_DOUBLE_EQ(back.slope, -0.05);
  EXPECT_EQ(back.source, "simulator, coverage 0.10");
  EXPECT_THROW(load_visibility_model(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
}

TEST(MilesLantuejoul, FractionOfPositionsInsideTheFrame) {
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(10, 20, 100, 200), 0.9 * 0.9);
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(0, 0, 100, 100), 1.0);
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(150, 10, 100, 100), 0.0);
  // The thesis's square form (1 - l/w)^2 for a square box of side l.
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(25, 25, 100, 100), (1 - 0.25) * (1 - 0.25));
}

TEST(VisibilityModel, BinnedShapeInterpolatesTheBinShares) {
  // Two bins of 1 mm: [1, 2) all 40 visible, [2, 3) 10 of 40 visible.
  std::vector<VisibilitySample> samples;
  for (int i = 0; i < 40; ++i) samples.push_back({1.5, true});
  for (int i = 0; i < 40; ++i) samples.push_back({2.5, i < 10});
  const VisibilityModel m = fit_visibility_model(samples, 1.0, 20, VisibilityShape::binned);
  EXPECT_DOUBLE_EQ(m.p_visible(1.5), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(2.5), 0.25);
  EXPECT_DOUBLE_EQ(m.p_visible(2.0), 0.625);  // halfway between the centres
  // Outside the bins, the line through the two shares (1.0 at 1.5, 0.25 at 2.5), clamped.
  EXPECT_DOUBLE_EQ(m.p_visible(0.5), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(3.0), 0.05);  // the line gives -0.125 there
  const std::string path = testing::TempDir() + "visibility_binned.yaml";
  save_visibility_model(path, m);
  const VisibilityModel back = load_visibility_model(path);
  EXPECT_DOUBLE_EQ(back.p_visible(2.0), 0.625);
  std::remove(path.c_str());
}
