#include "stats/batch_stats.h"

#include <cmath>
#include <limits>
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

TEST(BinomialInterval, ReportedHalfWidthIsTheWilsonOneAndIsNotZeroAtZero) {
  // 0 of 50: the Wilson upper bound is z^2 / (n + z^2) = 3.8416 / 53.8416 = 7.135 %, so the
  // reported half-width is 3.567 points where the thesis formula gives 0.
  const ProportionInterval r = binomial_interval(0, 50);
  EXPECT_NEAR(r.wilson_high, 7.135, 0.001);
  EXPECT_NEAR(r.wilson_half_width, 3.567, 0.001);
  // 50 of 50 mirrors it.
  const ProportionInterval all = binomial_interval(50, 50);
  EXPECT_NEAR(all.wilson_low, 100.0 - 7.135, 0.001);
  EXPECT_NEAR(all.wilson_half_width, 3.567, 0.001);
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

TEST(BatchAccumulator, GrainsInBatchAreTheKernelsItCounts) {
  BatchAccumulator acc(BatchParams{});
  acc.begin_frame(0);
  acc.add_grain(6.5, GrainClass::head);
  acc.add_grain(3.0, GrainClass::broken);
  acc.add_grain(6.0, GrainClass::unknown);                             // not classified: not counted
  acc.add_grain(std::numeric_limits<double>::quiet_NaN(), GrainClass::head);  // no length: not counted
  acc.add_grain(-1.0, GrainClass::head);
  EXPECT_EQ(acc.grains_in_batch(), 2u);
  EXPECT_EQ(acc.close_batch(true).measured, 2u);
  EXPECT_EQ(acc.grains_in_batch(), 0u);
}

TEST(BatchAccumulator, CountsAccumulate) {
  BatchAccumulator acc(BatchParams{});
  acc.begin_frame(0);
  acc.add_counts({10, 6, 2, 1, 1, 0});
  acc.begin_frame(1);
  acc.add_counts({4, 2, 0, 2, 0, 0});
  const BatchReport r = acc.close_batch(false);
  EXPECT_EQ(r.counts.objects, 14u);
  EXPECT_EQ(r.counts.edge, 3u);
}

TEST(BatchAccumulator, RejectsNonsenseParameters) {
  BatchParams p;
  p.batch_seconds = -1.0;
  auto make = [](const BatchParams& q) { BatchAccumulator acc(q); };
  EXPECT_THROW(make(p), std::invalid_argument);
  p = BatchParams{};
  p.threshold_mm = 0.0;
  EXPECT_THROW(make(p), std::invalid_argument);
  p = BatchParams{};
  p.band_edges = {0.5, 0.25};
  EXPECT_THROW(make(p), std::invalid_argument);
}

namespace {
GrainSample grain(double length, double area, GrainClass c, double bw = 10, double bh = 10) {
  GrainSample g;
  g.length_mm = length;
  g.area_mm2 = area;
  g.grain_class = c;
  g.bbox_width_px = bw;
  g.bbox_height_px = bh;
  return g;
}
}  // namespace

TEST(BatchAccumulator, ByMassUsesTheMassModel) {
  BatchParams p;
  p.mass_model.kind = MassModelKind::both;
  p.mass_model.both = {2.0, 0.0};  // mass = 2 A
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  acc.add_grain(grain(6.5, 10.0, GrainClass::head));   // 20 mg
  acc.add_grain(grain(3.0, 5.0, GrainClass::broken));  // 10 mg
  const BatchReport r = acc.close_batch(false);
  EXPECT_NEAR(r.by_mass.pct, 100.0 * 10.0 / 30.0, 1e-9);
  EXPECT_NEAR(r.mass_mg, 30.0, 1e-9);
  EXPECT_NEAR(r.broken_pct_count, 50.0, 1e-9);
}

TEST(BatchAccumulator, BayesCorrectionWeighsByOneOverVisibility) {
  // p(v|l) = 1 - 0.1 l: a 2 mm kernel is seen with 0.8, a 6 mm one with 0.4,
  // so one of each observed stands for 1.25 broken and 2.5 head: 33.3 % broken.
  BatchParams p;
  p.bias_correction = BiasCorrection::bayes;
  p.visibility.intercept = 1.0;
  p.visibility.slope = -0.1;
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  acc.add_grain(grain(2.0, 3.0, GrainClass::broken));
  acc.add_grain(grain(6.0, 10.0, GrainClass::head));
  const BatchReport r = acc.close_batch(false);
  EXPECT_NEAR(r.broken_pct_count, 50.0, 1e-9);  // uncorrected stays as it was
  EXPECT_NEAR(r.by_count_corrected.pct, 100.0 * 1.25 / 3.75, 1e-9);
  EXPECT_EQ(r.bias_correction, BiasCorrection::bayes);
}

TEST(BatchAccumulator, MilesLantuejoulWeighsByTheFrameArea) {
  // 100 x 100 frame: a 10 x 10 box fits in 90 x 90 of 100 x 100 positions
  // (0.81), a 50 x 50 box in 50 x 50 (0.25).
  BatchParams p;
  p.bias_correction = BiasCorrection::miles_lantuejoul;
  BatchAccumulator acc(p);
  acc.begin_frame(0, 100, 100);
  acc.add_grain(grain(2.0, 3.0, GrainClass::broken, 10, 10));
  acc.add_grain(grain(6.0, 10.0, GrainClass::head, 50, 50));
  const BatchReport r = acc.close_batch(false);
  EXPECT_NEAR(r.by_count_corrected.pct, 100.0 * (1 / 0.81) / (1 / 0.81 + 1 / 0.25), 1e-9);
}

TEST(BatchAccumulator, BandsHistogramAndWarning) {
  BatchParams p;
  p.head_length_mm = 8.0;  // bands at 2, 4, 6 mm
  p.histogram_bin_mm = 1.0;
  p.histogram_max_mm = 10.0;
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  for (double l : {1.0, 3.0, 3.5, 5.0, 7.0, 7.5, 20.0}) acc.add_grain(grain(l, 1.0, l < 6 ? GrainClass::broken : GrainClass::head));
  const BatchReport r = acc.close_batch(false);
  ASSERT_EQ(r.bands.pct_count.size(), 4u);
  EXPECT_NEAR(r.bands.pct_count[0], 100.0 / 7, 1e-9);
  EXPECT_NEAR(r.bands.pct_count[1], 200.0 / 7, 1e-9);
  EXPECT_NEAR(r.bands.pct_count[2], 100.0 / 7, 1e-9);
  EXPECT_NEAR(r.bands.pct_count[3], 300.0 / 7, 1e-9);
  ASSERT_EQ(r.length_histogram.size(), 10u);
  EXPECT_EQ(r.length_histogram[3], 2u);  // 3.0 and 3.5
  EXPECT_EQ(r.length_histogram[9], 1u);  // 20 mm lands in the last bin
  // 7 kernels are far fewer than the 4 * 57 * 43 / 1.34^2 = 5,460 needed.
  EXPECT_EQ(r.kernels_needed, kernels_needed(r.broken_pct_count, 1.34));
  EXPECT_FALSE(r.warning.empty());
}

TEST(BatchAccumulator, RollingPoolsTheLastBatches) {
  BatchParams p;
  p.rolling_batches = 2;
  BatchAccumulator acc(p);
  const std::vector<std::pair<int, int>> batches = {{10, 0}, {10, 5}, {10, 10}};  // (n, broken)
  std::vector<BatchReport> reports;
  for (const auto& [n, broken] : batches) {
    acc.begin_frame(0);
    for (int i = 0; i < n; ++i) acc.add_grain(grain(i < broken ? 3 : 6.5, 1, i < broken ? GrainClass::broken : GrainClass::head));
    reports.push_back(acc.close_batch(false));
  }
  EXPECT_NEAR(reports[0].rolling_broken_pct_count, 0.0, 1e-9);
  EXPECT_NEAR(reports[1].rolling_broken_pct_count, 25.0, 1e-9);
  EXPECT_NEAR(reports[2].rolling_broken_pct_count, 75.0, 1e-9);  // (5 + 10) / 20
  EXPECT_EQ(reports[2].rolling_batches, 2u);
  EXPECT_EQ(reports[2].rolling_singles, 20u);
}

// head-length-auto: kernels classified while the head length learns are held,
// and the batch counts every length-rule kernel with its one tau.
TEST(BatchAccumulator, HoldsTheBatchUntilTheHeadLengthSettlesThenUsesOneTau) {
  BatchParams p;
  p.batch_grains = 4;
  BatchAccumulator acc(p);
  const auto frame = [&](double tau, bool settled, std::vector<double> lengths) {
    acc.set_threshold_mm(tau);
    acc.set_head_length_mm(tau / 0.75);
    acc.set_head_length_settled(settled);
    acc.begin_frame(0);
    for (double l : lengths) {
      GrainSample g = grain(l, 10, l < tau ? GrainClass::broken : GrainClass::head);
      g.by_length_rule = true;
      acc.add_grain(g);
    }
  };
  // A 5.0 mm variety under the provisional 6.6 mm (tau 4.95): 4.8 mm whole kernels read as broken.
  frame(4.95, false, {4.8, 4.9, 5.0, 2.0, 4.8});
  EXPECT_FALSE(acc.full());  // 5 kernels, but the head length has not settled
  // Settled at 5.0 mm: tau 3.75.
  frame(3.75, true, {4.9, 1.5});
  ASSERT_TRUE(acc.full());
  const BatchReport r = acc.close_batch(false);
  EXPECT_TRUE(r.head_length_settled);
  EXPECT_EQ(r.threshold_mm, 3.75);
  EXPECT_EQ(r.measured, 7u);
  EXPECT_EQ(r.broken_count, 2u);  // 2.0 and 1.5 only: the 4.8 and 4.9 held kernels count as whole at 3.75
}

TEST(BatchAccumulator, AnUnsettledBatchClosedAtEosSaysSo) {
  BatchAccumulator acc(BatchParams{});
  acc.set_head_length_settled(false);
  acc.begin_frame(0);
  acc.add_grain(grain(6.0, 10, GrainClass::head));
  const BatchReport r = acc.close_batch(true);
  EXPECT_FALSE(r.head_length_settled);
  bool unsettled = false;
  for (const BatchWarning& w : r.checks.warnings) unsettled |= w.code == "head_length_unsettled";
  EXPECT_TRUE(unsettled);
}

TEST(BatchAccumulator, ShapeClassesAreNotReDecided) {
  BatchParams p;
  p.threshold_mm = 4.95;
  BatchAccumulator acc(p);
  acc.begin_frame(0);
  acc.add_grain(grain(3.0, 10, GrainClass::head));  // by_length_rule false: a shape posterior's decision
  EXPECT_EQ(acc.close_batch(false).broken_count, 0u);
}
