#include "stats/robust_mode.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace rice;

TEST(RobustMode, QuantileIsTheElementOfRankFloorQTimesNMinusOne) {
  std::vector<double> v = {5, 1, 4, 2, 3};  // sorted 1..5
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.75), 4.0);  // rank 3
  EXPECT_DOUBLE_EQ(quantile_of(v, 1.0), 5.0);
  std::vector<double> empty;
  EXPECT_TRUE(std::isnan(quantile_of(empty, 0.5)));
}

// Whole kernels at 6.0 mm, fragments at 2-4 mm and pairs at 12 mm: from a
// start inside the whole mode the window keeps only the whole kernels.
TEST(RobustMode, WindowedMedianSettlesOnTheModeItStartsIn) {
  std::vector<double> v;
  for (int i = 0; i < 50; ++i) v.push_back(5.8 + 0.4 * i / 49.0);  // median 6.0
  for (int i = 0; i < 40; ++i) v.push_back(2.0 + 2.0 * i / 39.0);
  for (int i = 0; i < 10; ++i) v.push_back(12.0);
  EXPECT_NEAR(windowed_median(v, 5.0, 0.8, 1.25, 3), 6.0, 1e-12);
  // Started among the pairs it stays there: the start must lie in the mode.
  EXPECT_DOUBLE_EQ(windowed_median(v, 12.0, 0.8, 1.25, 3), 12.0);
  // An empty window keeps the start.
  EXPECT_DOUBLE_EQ(windowed_median(v, 100.0, 0.8, 1.25, 3), 100.0);
}
