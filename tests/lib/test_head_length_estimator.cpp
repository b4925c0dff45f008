#include "stats/head_length_estimator.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/chute_sim.h"

using namespace rice;

namespace {
// Median true length of the simulator's head kernels: what the estimate should find.
struct Flow {
  double head_median = 0;
  std::vector<double> lengths;  // every kernel's true length, in stream order
};
Flow simulate(double head_length, double broken, uint64_t seed) {
  sim::SimParams p;
  p.width = 680;
  p.height = 512;
  p.head_length_mm = head_length;
  p.broken_fraction = broken;
  p.dust = 0;
  p.supersample = 1;
  p.noise = 0;
  p.coverage = 0.15;  // more kernels per rendered frame: the test needs only their truth
  sim::ChuteSimulator s(p, seed);
  Flow f;
  std::vector<double> heads;
  while (f.lengths.size() < 3000) {
    for (const auto& k : s.next_frame().kernels) {
      f.lengths.push_back(k.length_mm);
      if (!k.broken) heads.push_back(k.length_mm);
    }
  }
  std::sort(heads.begin(), heads.end());
  f.head_median = heads[heads.size() / 2];
  return f;
}
}  // namespace

class HeadLengthVarieties : public ::testing::TestWithParam<std::pair<double, double>> {};

// Varieties of 5.5 to 7.5 mm with 5 to 40 % broken: the estimate is within
// 1 % of the head kernels' median length (the simulator's head lengths have a
// 0.25 mm spread; 3,000 kernels pin the median to about +-0.01 mm).
TEST_P(HeadLengthVarieties, FindsTheWholeKernelLength) {
  const auto [head, broken] = GetParam();
  const Flow f = simulate(head, broken, 7);
  HeadLengthEstimator e;
  for (double l : f.lengths) e.add(l);
  EXPECT_NEAR(e.estimate(), f.head_median, 0.01 * head) << head << " mm, " << broken * 100 << " % broken";
}

INSTANTIATE_TEST_SUITE_P(Varieties, HeadLengthVarieties,
                         ::testing::Values(std::make_pair(5.5, 0.05), std::make_pair(5.5, 0.40),
                                           std::make_pair(6.6, 0.20), std::make_pair(7.5, 0.05),
                                           std::make_pair(7.5, 0.40)));

TEST(HeadLengthEstimator, FollowsAVarietyChange) {
  HeadLengthEstimatorParams p;
  p.window = 2000;
  HeadLengthEstimator e(p);
  for (double l : simulate(5.5, 0.2, 1).lengths) e.add(l);
  EXPECT_NEAR(e.estimate(), 5.5, 0.1);
  for (double l : simulate(7.5, 0.2, 2).lengths) e.add(l);  // 3,000 more fill the 2,000 window
  EXPECT_NEAR(e.estimate(), 7.5, 0.1);
}

// Only the last `window` lengths count: after 200 of 9.0 mm and 150 of 6.0 mm
// a window of 200 holds 50 of 9.0 and the 0.9 quantile (rank floor(0.9 * 199)
// = 179, past the 150 of 6.0) starts among them; after 30 more of 6.0 it holds
// 20 of 9.0, rank 179 is a 6.0, and the window [4.8, 7.5] around it holds only
// the 6.0s. (Without the eviction the second start would still be a 9.0.)
TEST(HeadLengthEstimator, ReadsOnlyTheLastWindowOfLengths) {
  HeadLengthEstimatorParams p;
  p.window = 200;
  p.min_kernels = 1;
  HeadLengthEstimator e(p);
  for (int i = 0; i < 200; ++i) e.add(9.0);
  for (int i = 0; i < 150; ++i) e.add(6.0);
  EXPECT_EQ(e.size(), 200u);
  EXPECT_DOUBLE_EQ(e.estimate(), 9.0);
  for (int i = 0; i < 30; ++i) e.add(6.0);
  EXPECT_DOUBLE_EQ(e.estimate(), 6.0);
}

TEST(HeadLengthEstimator, NoEstimateFromTooFewKernels) {
  HeadLengthEstimator e;
  for (int i = 0; i < 10; ++i) e.add(6.6);
  EXPECT_TRUE(std::isnan(e.estimate()));
  HeadLengthEstimatorParams bad;
  bad.low = 1.2;
  EXPECT_THROW(HeadLengthEstimator{bad}, std::invalid_argument);
}
