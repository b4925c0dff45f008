// One test per warning code, each with the condition just met and just missed.
#include "stats/batch_warnings.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "sim/chute_sim.h"

using namespace rice;

namespace {

GrainSample kernel(double length_mm, double width_mm) {
  GrainSample g;
  g.length_mm = length_mm;
  g.width_mm = width_mm;
  g.grain_class = length_mm < 4.95 ? GrainClass::broken : GrainClass::head;
  return g;
}

// n well-behaved kernels of a 6.6 x 2.0 mm variety, 10 % of them broken.
std::vector<GrainSample> one_variety(size_t n, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> length(6.6, 0.25), width(2.0, 0.1);
  std::uniform_real_distribution<double> fragment(0.25, 0.75);
  std::vector<GrainSample> g;
  for (size_t i = 0; i < n; ++i) g.push_back(kernel(i % 10 == 0 ? 6.6 * fragment(rng) : length(rng), width(rng)));
  return g;
}

BatchWarningInputs inputs(const std::vector<GrainSample>& grains) {
  BatchWarningInputs in;
  in.grains = &grains;
  in.objects = grains.size() + 10;
  in.touching = 10;
  in.ci95_half_width_pct = 1.0;
  in.target_half_width_pct = 1.34;
  in.threshold_mm = 4.95;
  in.head_length_mm = 6.6;
  return in;
}

std::vector<std::string> codes(const BatchChecks& c) {
  std::vector<std::string> out;
  for (const BatchWarning& w : c.warnings) {
    out.push_back(w.code);
    EXPECT_FALSE(w.message.empty());
    EXPECT_EQ(w.message.back(), '.') << w.message;  // a sentence
  }
  return out;
}
bool has(const BatchChecks& c, const char* code) {
  const std::vector<std::string> all = codes(c);
  return std::find(all.begin(), all.end(), code) != all.end();
}

}  // namespace

TEST(BatchWarnings, AWellBehavedBatchWarnsOfNothing) {
  const std::vector<GrainSample> g = one_variety(3000);
  EXPECT_TRUE(codes(check_batch(inputs(g), {})).empty());
}

TEST(BatchWarnings, FewSinglesBelowTheStatedCountOrTooWideAnInterval) {
  BatchWarningParams p;
  const std::vector<GrainSample> g = one_variety(1999);
  EXPECT_TRUE(has(check_batch(inputs(g), p), "few_singles"));  // 1,999 < 2,000
  const std::vector<GrainSample> enough = one_variety(2000);
  EXPECT_FALSE(has(check_batch(inputs(enough), p), "few_singles"));
  BatchWarningInputs in = inputs(enough);
  in.ci95_half_width_pct = 1.35;  // wider than the 1.34 asked for
  EXPECT_TRUE(has(check_batch(in, p), "few_singles"));
  const std::vector<GrainSample> none;
  BatchWarningInputs empty = inputs(none);
  empty.ci95_half_width_pct = not_measured();
  EXPECT_TRUE(has(check_batch(empty, p), "few_singles"));
}

TEST(BatchWarnings, MostRejectedAboveHalfTheObjects) {
  const std::vector<GrainSample> g = one_variety(2000);
  BatchWarningInputs in = inputs(g);
  // 99 of 135 objects rejected (the field case): 73 %.
  in.objects = 135;
  in.touching = 60;
  in.clump = 20;
  in.edge = 19;
  BatchChecks c = check_batch(in, {});
  EXPECT_TRUE(has(c, "most_rejected"));
  EXPECT_NEAR(c.rejected_pct, 100.0 * 99 / 135, 1e-9);
  in.touching = 28;  // 67 of 135 = 49.6 %
  EXPECT_FALSE(has(check_batch(in, {}), "most_rejected"));
}

TEST(BatchWarnings, ScaleImplausibleWhenTheMediansAreNotRice) {
  // The same kernels at twice the scale's error: 13.2 x 4.0 mm (length out), and at half: 3.3 x 1.0 (width out).
  std::vector<GrainSample> big = one_variety(2000), small = one_variety(2000);
  for (GrainSample& k : big) k.length_mm *= 2.0, k.width_mm *= 2.0;
  for (GrainSample& k : small) k.length_mm *= 0.5, k.width_mm *= 0.5;
  EXPECT_TRUE(has(check_batch(inputs(big), {}), "scale_implausible"));
  EXPECT_TRUE(has(check_batch(inputs(small), {}), "scale_implausible"));
  // A short, bold variety (Japonica, 4.8 x 2.9 mm) is rice.
  std::vector<GrainSample> japonica;
  for (int i = 0; i < 2000; ++i) japonica.push_back(kernel(4.8 + 0.001 * (i % 100), 2.9));
  EXPECT_FALSE(has(check_batch(inputs(japonica), {}), "scale_implausible"));
}

TEST(BatchWarnings, HeadLengthUnsettled) {
  const std::vector<GrainSample> g = one_variety(2000);
  BatchWarningInputs in = inputs(g);
  in.head_length_settled = false;
  EXPECT_TRUE(has(check_batch(in, {}), "head_length_unsettled"));
  in.head_length_settled = true;
  EXPECT_FALSE(has(check_batch(in, {}), "head_length_unsettled"));
}

TEST(BatchWarnings, AllBelowThreshold) {
  // A 4.6 mm Japonica lot under the 4.95 mm tau of a 6.6 mm head length: all "broken".
  std::vector<GrainSample> japonica;
  for (int i = 0; i < 2000; ++i) japonica.push_back(kernel(4.4 + 0.0002 * (i % 1000), 2.9));
  BatchChecks c = check_batch(inputs(japonica), {});
  EXPECT_TRUE(has(c, "all_below_threshold"));
  EXPECT_LT(c.max_length_mm, 4.95);
  // A few longer objects (pairs end to end, a longer kind) do not hide it:
  // 2,000 short and 100 at tau or above is 95.2 % short.
  for (int i = 0; i < 100; ++i) japonica.push_back(kernel(4.95 + 0.05 * (i % 60), 2.9));
  EXPECT_TRUE(has(check_batch(inputs(japonica), {}), "all_below_threshold"));
  // 2,000 short and 106 not: 94.97 %, under 95 %.
  for (int i = 0; i < 6; ++i) japonica.push_back(kernel(6.6, 2.9));
  EXPECT_FALSE(has(check_batch(inputs(japonica), {}), "all_below_threshold"));
  // A heavily broken lot of the right variety (60 % broken) is far from it.
  std::vector<GrainSample> broken_lot;
  for (int i = 0; i < 2000; ++i) broken_lot.push_back(kernel(i % 10 < 6 ? 3.0 : 6.6, 2.0));
  EXPECT_FALSE(has(check_batch(inputs(broken_lot), {}), "all_below_threshold"));
}

// mixed_lot on the simulator's kernels (their true Feret length and caliper
// width): a blend of a long slender variety and a short bold one trips it,
// each variety alone does not. The D values found are stated in docs/reports.md.
namespace {
std::vector<GrainSample> simulated_singles(double head_length_mm, double head_width_mm, size_t wanted, uint64_t seed) {
  sim::SimParams p;
  p.width = 640;
  p.height = 480;
  p.supersample = 1;
  p.head_length_mm = head_length_mm;
  p.head_width_mm = head_width_mm;
  p.broken_fraction = 0.2;
  sim::ChuteSimulator simulator(p, seed);
  std::vector<GrainSample> out;
  while (out.size() < wanted)
    for (const sim::KernelTruth& k : simulator.next_frame().kernels)
      if (k.status == sim::TruthStatus::single && out.size() < wanted) out.push_back(kernel(k.length_mm, k.width_mm));
  return out;
}
}  // namespace

TEST(BatchWarnings, MixedLotTripsOnABlendAndNotOnOneVariety) {
  const std::vector<GrainSample> long_grain = simulated_singles(7.0, 2.0, 1400, 11);
  const std::vector<GrainSample> short_grain = simulated_singles(5.2, 2.8, 600, 12);
  std::vector<GrainSample> blend = long_grain;
  blend.insert(blend.end(), short_grain.begin(), short_grain.end());
  BatchWarningInputs in = inputs(blend);
  in.head_length_mm = 7.0;
  in.threshold_mm = 5.25;
  const BatchChecks mixed = check_batch(in, {});
  EXPECT_TRUE(has(mixed, "mixed_lot"));
  EXPECT_GT(mixed.width_fit.ashman_d, 4.0);
  const BatchChecks one = check_batch(inputs(simulated_singles(6.6, 2.0, 2000, 13)), {});
  EXPECT_FALSE(has(one, "mixed_lot"));
  const BatchChecks again = check_batch(inputs(simulated_singles(6.6, 2.0, 2000, 14)), {});
  EXPECT_FALSE(has(again, "mixed_lot"));
  BatchWarningInputs bold_in = inputs(short_grain);
  bold_in.head_length_mm = 5.2;
  const BatchChecks bold = check_batch(bold_in, {});
  EXPECT_FALSE(has(bold, "mixed_lot"));
  std::printf("Ashman's D of the widths: blend 70/30 %.2f, 6.6 x 2.0 alone %.2f and %.2f, 5.2 x 2.8 alone %.2f\n",
              mixed.width_fit.ashman_d, one.width_fit.ashman_d, again.width_fit.ashman_d, bold.width_fit.ashman_d);
}
