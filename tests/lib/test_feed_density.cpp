#include <gtest/gtest.h>

#include <cmath>

#include "health/feed_density.h"

using rice::FeedCounts;
using rice::FeedDensityMonitor;
using rice::FeedDensityParams;

TEST(FeedDensity, SharesAndRatesOfTheCounts) {
  FeedDensityMonitor m(FeedDensityParams{4.0});
  EXPECT_TRUE(std::isnan(m.kernels_per_frame()));
  EXPECT_TRUE(std::isnan(m.touching_share()));
  // Constant frames: 10 kernels, 6 singles, 2 touching: share 2 / 8.
  for (int i = 0; i < 20; ++i) m.update(FeedCounts{10, 6, 2});
  EXPECT_DOUBLE_EQ(m.kernels_per_frame(), 10.0);
  EXPECT_DOUBLE_EQ(m.touching_share(), 0.25);
  EXPECT_EQ(m.frames_without_kernels(), 0u);
  for (int i = 0; i < 3; ++i) m.update(FeedCounts{0, 0, 0});
  EXPECT_EQ(m.frames_without_kernels(), 3u);
  EXPECT_NEAR(m.kernels_per_frame(), 10.0 * std::pow(0.75, 3), 1e-12);
  EXPECT_DOUBLE_EQ(m.touching_share(), 0.25);  // frames without kernels leave the share alone
  // A frame's share weighs 1/4 (the window): 0.25 + (1 - 0.25) / 4.
  m.update(FeedCounts{1, 0, 1});
  EXPECT_EQ(m.frames_without_kernels(), 0u);
  EXPECT_DOUBLE_EQ(m.touching_share(), 0.25 + 0.75 / 4.0);
  EXPECT_THROW(FeedDensityMonitor(FeedDensityParams{0.0}), std::invalid_argument);
}
