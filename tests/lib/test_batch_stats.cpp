#include "stats/batch_stats.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(BinomialInterval, HalfWidthMatchesThesisTable41) {
  // §4.1 Table 4.1: 2,000 kernels at 10 % broken give +-1.34 points, at 20 % +-1.79.
  EXPECT_NEAR(binomial_interval(200, 2000).half_width, 1.34, 0.005);
  EXPECT_NEAR(binomial_interval(400, 2000).half_width, 1.79, 0.005);
}

TEST(BinomialInterval, WilsonIntervalByHand) {
  // k = 10, n = 100: p = 0.1, z = 1.96; centre = (0.1 + 1.9208/100) / 1.038416 = 0.114800,
  // spread = 1.96/1.038416 * sqrt(0.0009 + 3.8416/40000) = 1.887492 * 0.0315635 = 0.059576.
  const ProportionInterval r = binomial_interval(10, 100);
  EXPECT_NEAR(r.pct, 10.0, 1e-12);
  EXPECT_NEAR(r.wilson_low, 5.5224, 0.002);
  EXPECT_NEAR(r.wilson_high, 17.4376, 0.002);
}

TEST(BinomialInterval, ZeroBrokenStillHasAnUpperBound) {
  const ProportionInterval r = binomial_interval(0, 50);
  EXPECT_EQ(r.pct, 0.0);
  EXPECT_EQ(r.half_width, 0.0);  // the thesis formula collapses at 0 ...
  EXPECT_EQ(r.wilson_low, 0.0);
  EXPECT_GT(r.wilson_high, 5.0);  // ... the Wilson bound does not (z^2/(n+z^2) = 7.1 %)
}

TEST(BinomialInterval, RejectsImpossibleCounts) {
  EXPECT_THROW(binomial_interval(0, 0), std::invalid_argument);
  EXPECT_THROW(binomial_interval(5, 4), std::invalid_argument);
}

TEST(BatchAccumulator, ClosesAtTheFrameThatReachesTheGrainCount) {
  BatchParams p;
  p.batch_grains = 5;
  p.threshold_mm = 4.95;
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  for (double l : {6.5, 6.7, 3.0}) acc.add_grain(l, l < 4.95 ? GrainClass::broken : GrainClass::head);
  EXPECT_FALSE(acc.full());
  acc.begin_frame(50'000'000);
  for (double l : {2.0, 6.6, 6.4}) acc.add_grain(l, l < 4.95 ? GrainClass::broken : GrainClass::head);
  EXPECT_TRUE(acc.full());
  const BatchReport r = acc.close_batch(false);
  EXPECT_EQ(r.batch, 0u);
  EXPECT_EQ(r.frames, 2u);
  EXPECT_EQ(r.measured, 6u);
  EXPECT_EQ(r.broken_count, 2u);
  EXPECT_NEAR(r.broken_pct_count, 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(r.mean_length_mm, (6.5 + 6.7 + 3.0 + 2.0 + 6.6 + 6.4) / 6.0, 1e-12);
  EXPECT_NEAR(r.median_length_mm, (6.4 + 6.5) / 2.0, 1e-12);  // sorted: 2 3 6.4 6.5 6.6 6.7
  EXPECT_EQ(r.first_pts_ns, 0);
  EXPECT_EQ(r.last_pts_ns, 50'000'000);
  EXPECT_TRUE(acc.empty());
  EXPECT_EQ(acc.close_batch(true).batch, 1u);
}

TEST(BatchAccumulator, ClosesByTime) {
  BatchParams p;
  p.batch_grains = 0;
  p.batch_seconds = 1.0;
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  EXPECT_FALSE(acc.full());
  acc.begin_frame(999'000'000);
  EXPECT_FALSE(acc.full());
  acc.begin_frame(1'000'000'000);
  EXPECT_TRUE(acc.full());
}

TEST(BatchAccumulator, OddMedianAndUnmeasuredIgnored) {
  BatchAccumulator acc(BatchParams{});
  acc.begin_frame(-1);
  acc.add_grain(5.0, GrainClass::head);
  acc.add_grain(1.0, GrainClass::broken);
  acc.add_grain(7.0, GrainClass::head);
  acc.add_grain(std::nan(""), GrainClass::head);
  acc.add_grain(3.0, GrainClass::unknown);
  const BatchReport r = acc.close_batch(true);
  EXPECT_TRUE(r.partial);
  EXPECT_EQ(r.measured, 3u);
  EXPECT_DOUBLE_EQ(r.median_length_mm, 5.0);
  EXPECT_EQ(r.first_pts_ns, -1);
}

TEST(BatchAccumulator, EmptyBatchHasNoFigures) {
  BatchAccumulator acc(BatchParams{});
  acc.begin_frame(0);
  const BatchReport r = acc.close_batch(true);
  EXPECT_EQ(r.measured, 0u);
  EXPECT_TRUE(std::isnan(r.broken_pct_count));
  EXPECT_TRUE(std::isnan(r.median_length_mm));
}

TEST(BatchAccumulator, TruthAndCountsAccumulate) {
  BatchAccumulator acc(BatchParams{});
  acc.begin_frame(0);
  acc.add_counts({10, 6, 2, 1, 1, 0});
  acc.add_truth({6, 1});
  acc.begin_frame(1);
  acc.add_counts({4, 2, 0, 2, 0, 0});
  acc.add_truth({3, 2});
  const BatchReport r = acc.close_batch(false);
  EXPECT_TRUE(r.has_truth);
  EXPECT_EQ(r.counts.objects, 14u);
  EXPECT_EQ(r.counts.edge, 3u);
  EXPECT_EQ(r.truth.singles, 9u);
  EXPECT_NEAR(r.truth_broken_pct_count, 100.0 * 3.0 / 9.0, 1e-12);
}

TEST(BatchAccumulator, RejectsNonsenseParameters) {
  BatchParams p;
  p.batch_seconds = -1.0;
  EXPECT_THROW(BatchAccumulator{p}, std::invalid_argument);
  p = BatchParams{};
  p.threshold_mm = 0.0;
  EXPECT_THROW(BatchAccumulator{p}, std::invalid_argument);
}
