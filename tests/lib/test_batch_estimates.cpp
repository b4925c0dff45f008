#include "stats/batch_estimates.h"
#include "stats/visibility_model.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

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

namespace {

// A synthetic flow: 20 % broken, uniform over 1.6-4.9 mm; heads about 6.6 mm.
// A kernel of length l is seen with p(l) = 0.92 - 0.02 l - 0.006 l^2 (curved,
// like the simulator's). Classes by the length rule at 4.95 mm.
struct SyntheticFlow {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};
  std::normal_distribution<double> head{6.6, 0.25};
  explicit SyntheticFlow(uint64_t seed) : rng(seed) {}
  static double p_true(double l) { return 0.92 - 0.02 * l - 0.006 * l * l; }
  double kernel_length() { return u(rng) < 0.2 ? 1.6 + 3.3 * u(rng) : std::max(5.3, head(rng)); }
  bool seen(double l) { return u(rng) < p_true(l); }
  std::vector<VisibilitySample> training(int kernels) {
    std::vector<VisibilitySample> s;
    for (int i = 0; i < kernels; ++i) {
      const double l = kernel_length();
      s.push_back({l, seen(l)});
    }
    return s;
  }
  std::vector<GrainSample> batch(int kernels) {  // the seen kernels of a flow of this many
    std::vector<GrainSample> grains;
    for (int i = 0; i < kernels; ++i) {
      const double l = kernel_length();
      if (seen(l)) grains.push_back(g(l, l < 4.95 ? GrainClass::broken : GrainClass::head, 0.5 + l * l / 4));
    }
    return grains;
  }
};

void weight(std::vector<GrainSample>& grains, const VisibilityModel& m) {
  for (GrainSample& s : grains) s.weight = 1.0 / m.p_visible(s.length_mm);
}

struct Spread {
  double sum = 0, sum2 = 0, predicted = 0;
  int n = 0;
  void add(double x, double predicted_half_width) {
    sum += x, sum2 += x * x, predicted += predicted_half_width * predicted_half_width / 4, ++n;
  }
  double variance() const { return (sum2 - sum * sum / n) / (n - 1); }
  double mean_predicted_variance() const { return predicted / n; }
};

}  // namespace

TEST(BatchEstimates, ModelTermMatchesMonteCarloOfTheFit) {
  // One fixed batch, p(v|l) fitted afresh on each of many training samples:
  // the spread of the corrected estimate is the fit's alone, and the delta
  // method's model term must predict it (by count and by mass).
  SyntheticFlow flow(5);
  std::vector<GrainSample> grains = flow.batch(60000);
  Spread count, mass;
  for (int r = 0; r < 300; ++r) {
    const VisibilityModel m = fit_visibility_model(flow.training(8000), 0.25, 20, VisibilityShape::binned);
    weight(grains, m);
    const RatioEstimate c = broken_share_by_count(grains, true, &m), w = broken_share_by_mass(grains, true, &m);
    count.add(c.pct, c.model_half_width);
    mass.add(w.pct, w.model_half_width);
    EXPECT_NEAR(c.half_width * c.half_width, c.sampling_half_width * c.sampling_half_width +
                                                 c.model_half_width * c.model_half_width, 1e-9);
  }
  EXPECT_NEAR(count.mean_predicted_variance() / count.variance(), 1.0, 0.25);
  EXPECT_NEAR(mass.mean_predicted_variance() / mass.variance(), 1.0, 0.25);
  // The model term is not negligible here: it is the larger part of the spread.
  EXPECT_GT(count.mean_predicted_variance(), 1e-2);
}

TEST(BatchEstimates, TotalIntervalMatchesMonteCarloOfBatchAndFit) {
  // Fresh training sample and fresh batch each time: the spread of the
  // corrected estimate is sampling plus model, and so must be half_width^2 / 4;
  // the sampling part alone is too narrow.
  SyntheticFlow flow(9);
  Spread total, sampling_only;
  for (int r = 0; r < 300; ++r) {
    const VisibilityModel m = fit_visibility_model(flow.training(8000), 0.25, 20, VisibilityShape::binned);
    std::vector<GrainSample> grains = flow.batch(20000);
    weight(grains, m);
    const RatioEstimate c = broken_share_by_count(grains, true, &m);
    total.add(c.pct, c.half_width);
    sampling_only.add(c.pct, c.sampling_half_width);
  }
  EXPECT_NEAR(total.mean_predicted_variance() / total.variance(), 1.0, 0.25);
  EXPECT_LT(sampling_only.mean_predicted_variance() / total.variance(), 0.8);
}

TEST(BatchEstimates, NoModelTermWithoutAModel) {
  const std::vector<GrainSample> grains = {g(3, GrainClass::broken, 1, 2), g(6, GrainClass::head, 1, 1),
                                           g(6, GrainClass::head, 1, 1)};
  const RatioEstimate r = broken_share_by_count(grains, true);
  EXPECT_DOUBLE_EQ(r.model_half_width, 0.0);
  EXPECT_DOUBLE_EQ(r.half_width, r.sampling_half_width);
}
