#include "singles/singles_limits.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {

// A flow of candidates: whole kernels of length L and width W (normal, 4 %
// relative spread), broken fragments of 1/4 to 3/4 of L, and touching pairs
// without a corner (end to end: twice as long).
void feed(SinglesLimitsEstimator& e, double length, double width, int n, double broken_share, double pair_share,
          uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> rel(1.0, 0.04);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double r = u(rng);
    if (r < broken_share)
      e.add(length * (0.25 + 0.5 * u(rng)), width * rel(rng));
    else if (r < broken_share + pair_share)
      e.add(2.0 * length * rel(rng), width * rel(rng));
    else
      e.add(length * rel(rng), width * rel(rng));
  }
}

}  // namespace

TEST(SinglesLimits, TheThesisVarietyGetsTheThesisLimits) {
  // 6.6 x 2.0 mm kernels: 8.2 and 2.7 mm (Exp. 4.4), within the sampling error of 2,000 candidates.
  SinglesLimitsEstimator e;
  feed(e, 6.6, 2.0, 2000, 0.10, 0.03, 1);
  const SinglesLimits l = e.limits(LwcParams{});
  EXPECT_TRUE(l.learned);
  EXPECT_NEAR(l.max_length_mm, 8.2, 0.05);
  EXPECT_NEAR(l.max_width_mm, 2.7, 0.02);
}

TEST(SinglesLimits, ABoldVarietyGetsWiderLimitsAndALongOneLonger) {
  // Japonica-like 5.2 x 2.8 mm and Basmati-like 7.5 x 1.9 mm, 25 % broken, 5 % pairs.
  SinglesLimitsEstimator bold, slender;
  feed(bold, 5.2, 2.8, 2000, 0.25, 0.05, 2);
  feed(slender, 7.5, 1.9, 2000, 0.25, 0.05, 3);
  const SinglesLimits b = bold.limits(LwcParams{}), s = slender.limits(LwcParams{});
  EXPECT_NEAR(b.max_width_mm, 2.8 * 1.35, 0.05);
  EXPECT_NEAR(b.max_length_mm, 5.2 * 8.2 / 6.6, 0.08);
  EXPECT_NEAR(s.max_length_mm, 7.5 * 8.2 / 6.6, 0.1);
  EXPECT_NEAR(s.max_width_mm, 1.9 * 1.35, 0.03);
  // A bold whole kernel 1.1 x its width wide is inside its variety's limit, outside the thesis's.
  EXPECT_GT(b.max_width_mm, 2.8 * 1.1);
  EXPECT_LT(LwcParams{}.max_width_mm, 2.8 * 1.1);
}

TEST(SinglesLimits, HeavyBreakageAndPairsDoNotPullTheWholeKernel) {
  // 75 % broken and 6 % pairs: the 90th percentile still starts in the whole mode.
  SinglesLimitsEstimator e;
  feed(e, 6.0, 2.2, 2000, 0.75, 0.06, 4);
  EXPECT_NEAR(e.whole_length_mm(), 6.0, 0.1);
  EXPECT_NEAR(e.whole_width_mm(), 2.2, 0.03);
}

// A blend of a long slender and a short bold variety (Basmati 7.5 x 1.85 mm,
// Karacadag 4.5 x 2.8 mm, half each): the limits keep the single kernels of
// both, the length from the longer, the width from the wider.
TEST(SinglesLimits, ABlendGetsLimitsThatKeepEveryVariety) {
  SinglesLimitsEstimator e;
  std::mt19937_64 rng(9);
  std::normal_distribution<double> rel(1.0, 0.04);
  for (int i = 0; i < 2000; ++i) {
    if (i % 2) e.add(7.5 * rel(rng), 1.85 * rel(rng));
    else e.add(4.5 * rel(rng), 2.8 * rel(rng));
  }
  const SinglesLimits l = e.limits(LwcParams{});
  EXPECT_NEAR(l.max_length_mm, 7.5 * 8.2 / 6.6, 0.15);
  EXPECT_NEAR(l.max_width_mm, 2.8 * 1.35, 0.1);
  EXPECT_GT(l.max_length_mm, 7.5 * 1.12);  // 3 sd above the long variety
  EXPECT_GT(l.max_width_mm, 2.8 * 1.12);
}

// A variety with a second, longer whole kernel (the Koklu "Jasmine" photos:
// 80 % about 5.6 x 1.85 mm, 20 % about 7.5 x 2.42 mm with a broader spread),
// 10 % broken pieces: the limits are those of the longer and wider mode,
// 1.24 x 7.5 and 1.35 x 2.42 mm, so that its single kernels are kept, and
// they stay there from 200 candidates on (every 50 candidates checked) instead
// of following whichever mode a start lands in.
TEST(SinglesLimits, ASecondLongerModeSetsTheLimitsAndTheyHold) {
  SinglesLimitsEstimator e;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> tight(1.0, 0.04), broad(1.0, 0.06);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double long_limit = 7.5 * 8.2 / 6.6, wide_limit = 2.42 * 1.35;
  int checked = 0;
  for (int i = 1; i <= 3000; ++i) {
    const double r = u(rng);
    const bool longer = u(rng) < 0.2;
    const double length = longer ? 7.5 * broad(rng) : 5.6 * tight(rng);
    const double width = longer ? 2.42 * broad(rng) : 1.85 * tight(rng);
    e.add(r < 0.1 ? length * (0.25 + 0.5 * u(rng)) : length, width);
    if (i >= 200 && i % 50 == 0) {
      ++checked;
      const SinglesLimits l = e.limits(LwcParams{});
      ASSERT_TRUE(l.learned);
      // Sampling error of a mode of ~40-400 values with 6 % spread: within 4 %.
      EXPECT_NEAR(l.max_length_mm, long_limit, 0.04 * long_limit) << i;
      EXPECT_NEAR(l.max_width_mm, wide_limit, 0.04 * wide_limit) << i;
      // The longer kernels' 3 sd point is inside: they are kept.
      EXPECT_GT(l.max_length_mm, 7.5 * 1.18) << i;
    }
  }
  EXPECT_EQ(checked, 57);
}

// A minor length mode below a tenth of the main one is not a whole kernel of
// the flow (a few stray long kernels, or corner-free pairs, must not open the
// limit): 2,000 whole kernels at 6.0 mm and 120 objects at 8.4 mm (6 %).
TEST(SinglesLimits, AFewStrayLongObjectsDoNotOpenTheLimit) {
  SinglesLimitsEstimator e;
  std::mt19937_64 rng(12);
  std::normal_distribution<double> rel(1.0, 0.04);
  for (int i = 0; i < 2000; ++i) e.add(i % 16 == 0 ? 8.4 * rel(rng) : 6.0 * rel(rng), 2.0 * rel(rng));
  EXPECT_NEAR(e.whole_length_mm(), 6.0, 0.05);
}

TEST(SinglesLimits, UntilEnoughCandidatesTheFallbackIsUsed) {
  SinglesLimitsParams p;
  p.min_candidates = 200;
  SinglesLimitsEstimator e(p);
  feed(e, 5.0, 3.0, 199, 0.1, 0.0, 5);
  LwcParams fixed;
  fixed.max_length_mm = 8.2;
  fixed.max_width_mm = 2.7;
  SinglesLimits l = e.limits(fixed);
  EXPECT_FALSE(l.learned);
  EXPECT_DOUBLE_EQ(l.max_length_mm, 8.2);
  EXPECT_DOUBLE_EQ(l.max_width_mm, 2.7);
  EXPECT_TRUE(std::isnan(e.whole_length_mm()));
  feed(e, 5.0, 3.0, 1, 0.0, 0.0, 6);
  l = e.limits(fixed);
  EXPECT_TRUE(l.learned);
  EXPECT_NEAR(l.max_width_mm, 3.0 * 1.35, 0.1);
}

TEST(SinglesLimits, FollowsAChangeOfVarietyWithinOneWindow) {
  SinglesLimitsParams p;
  p.window = 1000;
  SinglesLimitsEstimator e(p);
  feed(e, 6.6, 2.0, 1000, 0.1, 0.0, 7);
  feed(e, 5.0, 3.0, 1000, 0.1, 0.0, 8);
  EXPECT_NEAR(e.whole_width_mm(), 3.0, 0.03);
  EXPECT_EQ(e.size(), 1000u);
}

TEST(SinglesLimits, IgnoresNonsenseAndRefusesNonsenseParameters) {
  SinglesLimitsEstimator e;
  e.add(NAN, 2.0);
  e.add(5.0, -1.0);
  e.add(INFINITY, 2.0);
  EXPECT_EQ(e.size(), 0u);
  SinglesLimitsParams p;
  p.min_candidates = 0;
  EXPECT_THROW(SinglesLimitsEstimator{p}, std::invalid_argument);
  p = {};
  p.width_factor = 0.9;
  EXPECT_THROW(SinglesLimitsEstimator{p}, std::invalid_argument);
}

// Before 200 candidates: what whole rice can be (12 x 4.5 mm), not the
// thesis's 2.7 mm width, so that a bold variety's first kernels are kept.
TEST(SinglesLimits, WarmUpLimitsKeepAnyRiceThenTheLearnedOnesApply) {
  SinglesLimitsEstimator e;
  LwcParams base;
  base.corner_window = 9;
  LwcParams now = e.lwc_params(base);
  EXPECT_DOUBLE_EQ(now.max_length_mm, 12.0);
  EXPECT_DOUBLE_EQ(now.max_width_mm, 4.5);
  EXPECT_EQ(now.corner_window, 9);
  feed(e, 6.6, 2.0, 300, 0.1, 0.0, 10);
  now = e.lwc_params(base);
  EXPECT_NEAR(now.max_length_mm, 8.2, 0.1);
  EXPECT_NEAR(now.max_width_mm, 2.7, 0.05);
  EXPECT_EQ(now.corner_window, 9);
}
