#include "stats/robust_mode.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace rice;

TEST(RobustMode, QuantileIsTheElementOfRankFloorQTimesNMinusOne) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 0.75), 4.0);  // rank 3
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 0.7), 3.0);   // rank floor(2.8) = 2
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(sorted_quantile({}, 0.5)));
}

// Whole kernels at 6.0 mm, fragments at 2-4 mm and pairs at 12 mm: from a
// start inside the whole mode the window keeps only the whole kernels.
TEST(RobustMode, WindowedMedianSettlesOnTheModeItStartsIn) {
  std::vector<double> v;
  for (int i = 0; i < 50; ++i) v.push_back(5.8 + 0.4 * i / 49.0);  // median 6.0
  for (int i = 0; i < 40; ++i) v.push_back(2.0 + 2.0 * i / 39.0);
  for (int i = 0; i < 10; ++i) v.push_back(12.0);
  std::sort(v.begin(), v.end());
  EXPECT_NEAR(windowed_median(v, 5.0, 0.8, 1.25, 3), 6.0, 1e-12);
  // Started among the pairs it stays there: the start must lie in the mode.
  EXPECT_DOUBLE_EQ(windowed_median(v, 12.0, 0.8, 1.25, 3), 12.0);
  // An empty window keeps the start.
  EXPECT_DOUBLE_EQ(windowed_median(v, 100.0, 0.8, 1.25, 3), 100.0);
}

// Two whole-kernel lengths, 850 values evenly over 5.3-5.9 mm (centre 5.6) and
// 150 over 7.2-8.0 mm (centre 7.6), with 100 fragments over 1.5-4.2 mm: a
// +-10 % window finds both modes, each with all of its values in its window
// (5.6 +- 0.56 holds 5.3-5.9, none of 7.2-8.0; 7.6 +- 0.76 holds 7.2-8.0).
TEST(RobustMode, SampleModesFindsBothWholeKernelLengths) {
  std::vector<double> v;
  for (int i = 0; i < 850; ++i) v.push_back(5.3 + 0.6 * i / 849.0);
  for (int i = 0; i < 150; ++i) v.push_back(7.2 + 0.8 * i / 149.0);
  for (int i = 0; i < 100; ++i) v.push_back(1.5 + 2.7 * i / 99.0);
  std::sort(v.begin(), v.end());
  const std::vector<SampleMode> modes = sample_modes(v, 0.10, 10);
  ASSERT_FALSE(modes.empty());
  for (size_t i = 1; i < modes.size(); ++i) EXPECT_LT(modes[i - 1].centre, modes[i].centre);
  const auto near = [&](double centre) {
    const SampleMode* best = &modes[0];
    for (const SampleMode& m : modes)
      if (std::abs(m.centre - centre) < std::abs(best->centre - centre)) best = &m;
    return *best;
  };
  const SampleMode short_mode = near(5.6), long_mode = near(7.6);
  EXPECT_NEAR(short_mode.centre, 5.6, 0.01);
  EXPECT_NEAR(long_mode.centre, 7.6, 0.01);
  EXPECT_EQ(short_mode.count, 850u);
  EXPECT_EQ(long_mode.count, 150u);
  EXPECT_TRUE(sample_modes({}, 0.1, 10).empty());
}
