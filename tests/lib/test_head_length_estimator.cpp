#include "stats/head_length_estimator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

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
// = 179, past the 150 of 6.0) starts among them, and the 6.0s are under 3/4
// of 9.0 (6.75): broken beside those; after 30 more of 6.0 it holds 20 of 9.0,
// rank 179 is a 6.0, every kernel is at least 3/4 of 6.0 and the median of all
// 200 is 6.0. (Without the eviction the second start would still be a 9.0.)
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
  bad.whole_share = 1.2;
  EXPECT_THROW(HeadLengthEstimator{bad}, std::invalid_argument);
  bad = {};
  bad.max_iterations = 0;
  EXPECT_THROW(HeadLengthEstimator{bad}, std::invalid_argument);
}

namespace {
// A lot whose whole kernels are of two lengths, 5.6 mm and, for long_share of
// them, 7.5 mm (each with a 4 % spread, as the Koklu set's "Jasmine" photos:
// docs/statistics.md, "Whole-kernel length from the stream"), broken_share of the
// kernels cut to 25-75 % of their length, in random order.
struct Lot {
  std::vector<double> lengths;
  double whole_median = 0;  // the standards' head length: the median of the whole kernels
};
Lot two_length_lot(double long_share, double broken_share, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), cut(0.25, 0.75);
  std::normal_distribution<double> short_kernel(5.6, 0.22), long_kernel(7.5, 0.3);
  Lot lot;
  std::vector<double> whole;
  for (int i = 0; i < 3000; ++i) {
    const double parent = unit(rng) < long_share ? long_kernel(rng) : short_kernel(rng);
    if (unit(rng) < broken_share) {
      lot.lengths.push_back(parent * cut(rng));
    } else {
      lot.lengths.push_back(parent);
      whole.push_back(parent);
    }
  }
  std::sort(whole.begin(), whole.end());
  lot.whole_median = whole[whole.size() / 2];
  return lot;
}
}  // namespace

// The estimate is the median of the whole kernels even where a tenth to two
// fifths of them are a longer kernel. The estimator before this (the median
// within [0.8 L, 1.25 L] from the 90th percentile) found the longer mode,
// about 7.4 mm, on 17 of these 24 lots: tau 5.55 mm instead of about 4.2,
// under which some 40 % of the shorter whole kernels read broken.
TEST(HeadLengthEstimator, ALotWithALongerAdmixtureGetsTheMedianOfItsWholeKernels) {
  for (double long_share : {0.1, 0.2, 0.3, 0.4}) {
    for (double broken_share : {0.1, 0.3}) {
      for (unsigned seed : {1u, 2u, 3u}) {
        const Lot lot = two_length_lot(long_share, broken_share, seed);
        HeadLengthEstimator e;
        for (double l : lot.lengths) e.add(l);
        EXPECT_NEAR(e.estimate(), lot.whole_median, 0.05)
            << long_share << " long, " << broken_share << " broken, seed " << seed;
      }
    }
  }
}

// Two varieties in equal shares are a blend, not one lot: where the shorter
// one's whole kernels are all under 3/4 of the longer's (4.45 against 7.5 mm)
// the estimate stays with the longer variety, as the mixed_lot warning expects.
TEST(HeadLengthEstimator, ABlendOfAShortAndALongVarietyKeepsTheLongerOne) {
  std::mt19937 rng(5);
  std::normal_distribution<double> basmati(7.5, 0.3), karacadag(4.45, 0.18);
  HeadLengthEstimator e;
  for (int i = 0; i < 3000; ++i) e.add(i % 2 ? basmati(rng) : karacadag(rng));
  EXPECT_NEAR(e.estimate(), 7.5, 0.05);
}
