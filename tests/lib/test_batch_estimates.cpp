#include "stats/batch_estimates.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {
GrainSample g(double length, GrainClass c, double mass = 1.0, double weight = 1.0) {
  GrainSample s;
  s.length_mm = length;
  s.grain_class = c;
  s.mass_mg = mass;
  s.weight = weight;
  return s;
}
}  // namespace

TEST(BatchEstimates, CountShareAndHalfWidthByHand) {
  // 1 broken of 4: R = 0.25; z = (0.75, -0.25, -0.25, -0.25); sum z^2 = 0.75;
  // var = 4/3 * 0.75 / 16 = 0.0625; half-width = 2 * 0.25 = 50 points.
  const std::vector<GrainSample> grains = {g(3, GrainClass::broken), g(6, GrainClass::head), g(6, GrainClass::head),
                                           g(6, GrainClass::head)};
  const RatioEstimate r = broken_share_by_count(grains, false);
  EXPECT_NEAR(r.pct, 25.0, 1e-12);
  EXPECT_NEAR(r.half_width, 50.0, 1e-9);
  EXPECT_NEAR(r.effective_n, 4.0, 1e-12);
}

TEST(BatchEstimates, MassShareAndWeights) {
  const std::vector<GrainSample> grains = {g(3, GrainClass::broken, 2.0, 3.0), g(6, GrainClass::head, 18.0, 1.0)};
  EXPECT_NEAR(broken_share_by_mass(grains, false).pct, 10.0, 1e-12);
  EXPECT_NEAR(broken_share_by_mass(grains, true).pct, 100.0 * 6.0 / 24.0, 1e-12);
  EXPECT_NEAR(broken_share_by_count(grains, true).pct, 75.0, 1e-12);
  EXPECT_NEAR(broken_share_by_count(grains, true).effective_n, 16.0 / 10.0, 1e-12);
}

TEST(BatchEstimates, EmptyGivesNoFigure) {
  EXPECT_TRUE(std::isnan(broken_share_by_count({}, false).pct));
  EXPECT_TRUE(std::isnan(broken_share_by_mass({g(3, GrainClass::broken, 0.0)}, false).pct));
}

TEST(BatchEstimates, KernelsNeededMatchesTable41) {
  EXPECT_EQ(kernels_needed(10.0, 1.34), 2005u);  // 4 * 10 * 90 / 1.34^2 = 2004.9
  EXPECT_THROW(kernels_needed(10.0, 0.0), std::invalid_argument);
}

TEST(BatchEstimates, BandEdgesAreHalfOpen) {
  const std::vector<GrainSample> grains = {g(2.0, GrainClass::broken, 1), g(1.999, GrainClass::broken, 3)};
  const BandShares b = band_shares(grains, {0.25, 0.5, 0.75}, 8.0);  // edges at 2, 4, 6 mm
  EXPECT_NEAR(b.pct_count[0], 50.0, 1e-12);
  EXPECT_NEAR(b.pct_count[1], 50.0, 1e-12);
  EXPECT_NEAR(b.pct_mass[0], 75.0, 1e-12);
  EXPECT_THROW(band_shares(grains, {0.5, 0.5}, 8.0), std::invalid_argument);
  EXPECT_THROW(band_shares(grains, {0.5}, 0.0), std::invalid_argument);
}
