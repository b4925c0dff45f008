#include "stats/visibility_model.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(VisibilityModel, FitRecoversALinearVisibility) {
  // Kernels of lengths 1..8 mm, each seen with probability 0.9 - 0.08 l.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> length(1.0, 8.0), u(0.0, 1.0);
  std::vector<VisibilitySample> samples;
  for (int i = 0; i < 200000; ++i) {
    const double l = length(rng);
    samples.push_back({l, u(rng) < 0.9 - 0.08 * l});
  }
  const VisibilityModel m = fit_visibility_model(samples, 0.25, 20);
  EXPECT_NEAR(m.intercept, 0.9, 0.01);
  EXPECT_NEAR(m.slope, -0.08, 0.002);
  EXPECT_NEAR(m.fitted_min_mm, 1.0, 0.25);
  EXPECT_NEAR(m.fitted_max_mm, 8.0, 0.25);
}

TEST(VisibilityModel, ClampsWhereExtrapolated) {
  VisibilityModel m;
  m.intercept = 1.2;
  m.slope = -0.2;
  m.min_probability = 0.05;
  EXPECT_DOUBLE_EQ(m.p_visible(0.0), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(2.0), 0.8);
  EXPECT_DOUBLE_EQ(m.p_visible(10.0), 0.05);
}

TEST(VisibilityModel, NeedsEnoughData) {
  EXPECT_THROW(fit_visibility_model({{1.0, true}, {2.0, false}}, 0.25, 20), std::invalid_argument);
  EXPECT_THROW(fit_visibility_model({}, 0.0, 1), std::invalid_argument);
}

TEST(VisibilityModel, FileRoundTrip) {
  const std::string path = testing::TempDir() + "visibility_test.yaml";
  VisibilityModel m;
  m.intercept = 0.95;
  m.slope = -0.05;
  m.source = "simulator, coverage 0.10";
  save_visibility_model(path, m);
  const VisibilityModel back = load_visibility_model(path);
  EXPECT_DOUBLE_EQ(back.intercept, 0.95);
  EXPECT_DOUBLE_EQ(back.slope, -0.05);
  EXPECT_EQ(back.source, "simulator, coverage 0.10");
  EXPECT_THROW(load_visibility_model(path + ".missing"), std::runtime_error);
  std::remove(path.c_str());
}

TEST(MilesLantuejoul, FractionOfPositionsInsideTheFrame) {
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(10, 20, 100, 200), 0.9 * 0.9);
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(0, 0, 100, 100), 1.0);
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(150, 10, 100, 100), 0.0);
  // The thesis's square form (1 - l/w)^2 for a square box of side l.
  EXPECT_DOUBLE_EQ(miles_lantuejoul_probability(25, 25, 100, 100), (1 - 0.25) * (1 - 0.25));
}

TEST(VisibilityModel, BinnedShapeInterpolatesTheBinShares) {
  // Two bins of 1 mm: [1, 2) all 40 visible, [2, 3) 10 of 40 visible.
  std::vector<VisibilitySample> samples;
  for (int i = 0; i < 40; ++i) samples.push_back({1.5, true});
  for (int i = 0; i < 40; ++i) samples.push_back({2.5, i < 10});
  const VisibilityModel m = fit_visibility_model(samples, 1.0, 20, VisibilityShape::binned);
  EXPECT_DOUBLE_EQ(m.p_visible(1.5), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(2.5), 0.25);
  EXPECT_DOUBLE_EQ(m.p_visible(2.0), 0.625);  // halfway between the centres
  // Outside the bins, the line through the two shares (1.0 at 1.5, 0.25 at 2.5), clamped.
  EXPECT_DOUBLE_EQ(m.p_visible(0.5), 1.0);
  EXPECT_DOUBLE_EQ(m.p_visible(3.0), 0.05);  // the line gives -0.125 there
  const std::string path = testing::TempDir() + "visibility_binned.yaml";
  save_visibility_model(path, m);
  const VisibilityModel back = load_visibility_model(path);
  EXPECT_DOUBLE_EQ(back.p_visible(2.0), 0.625);
  std::remove(path.c_str());
}

TEST(VisibilityModel, GradientMatchesFiniteDifferences) {
  // Bins of 1 mm centred at 1.5, 2.5, 3.5 (the middle one without a share) and a line.
  VisibilityModel m;
  m.intercept = 0.9;
  m.slope = -0.1;
  m.bin_mm = 1.0;
  m.first_bin_centre_mm = 1.5;
  m.bin_shares = {0.8, NAN, 0.6};
  m.bin_kernels = {100, 0, 100};
  ASSERT_EQ(m.parameter_count(), 5u);
  const auto numeric = [&](double l, size_t k) {
    VisibilityModel hi = m, lo = m;
    const double h = 1e-6;
    double* p_hi = k == 0 ? &hi.intercept : k == 1 ? &hi.slope : &hi.bin_shares[k - 2];
    double* p_lo = k == 0 ? &lo.intercept : k == 1 ? &lo.slope : &lo.bin_shares[k - 2];
    *p_hi += h;
    *p_lo -= h;
    return (hi.p_visible(l) - lo.p_visible(l)) / (2 * h);
  };
  for (double l : {1.2, 1.7, 2.2, 2.8, 3.6, 5.0}) {
    std::vector<std::pair<size_t, double>> g;
    m.p_visible_gradient(l, g);
    std::vector<double> dense(m.parameter_count(), 0.0);
    for (const auto& [k, d] : g) dense[k] += d;
    for (size_t k = 0; k < m.parameter_count(); ++k) EXPECT_NEAR(dense[k], numeric(l, k), 1e-6) << l << " " << k;
  }
  // Clamped (the line gives 0.9 - 0.1 * 9 = 0 < 0.05): no gradient.
  std::vector<std::pair<size_t, double>> g;
  m.p_visible_gradient(9.0, g);
  EXPECT_TRUE(g.empty());
}

TEST(VisibilityModel, LineCovarianceMatchesMonteCarlo) {
  // The stored covariance of intercept and slope against the spread of the
  // fitted line over many independent labelled samples of the same flow.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> length(1.0, 7.0), u(0.0, 1.0);
  const int reps = 300;
  double si = 0, ss = 0, sii = 0, sss = 0, sis = 0, vi = 0, vs = 0, cis = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<VisibilitySample> samples;
    for (int i = 0; i < 3000; ++i) {
      const double l = length(rng);
      samples.push_back({l, u(rng) < 0.95 - 0.1 * l});
    }
    const VisibilityModel m = fit_visibility_model(samples, 0.5, 20);
    si += m.intercept, ss += m.slope;
    sii += m.intercept * m.intercept, sss += m.slope * m.slope, sis += m.intercept * m.slope;
    vi += m.var_intercept, vs += m.var_slope, cis += m.cov_intercept_slope;
  }
  const double n = reps;
  const double mc_vi = (sii - si * si / n) / (n - 1), mc_vs = (sss - ss * ss / n) / (n - 1);
  const double mc_cis = (sis - si * ss / n) / (n - 1);
  EXPECT_NEAR(vi / n / mc_vi, 1.0, 0.25);
  EXPECT_NEAR(vs / n / mc_vs, 1.0, 0.25);
  EXPECT_NEAR(cis / n / mc_cis, 1.0, 0.25);
  EXPECT_LT(cis / n, 0.0);  // a higher intercept comes with a steeper fall
}

TEST(VisibilityModel, FileKeepsTheFitsUncertainty) {
  std::vector<VisibilitySample> samples;
  for (int i = 0; i < 40; ++i) samples.push_back({1.5, i < 30});
  for (int i = 0; i < 80; ++i) samples.push_back({2.5, i < 20});
  const VisibilityModel m = fit_visibility_model(samples, 1.0, 20, VisibilityShape::binned);
  ASSERT_EQ(m.bin_kernels.size(), 2u);
  EXPECT_DOUBLE_EQ(m.bin_kernels[0], 40);
  EXPECT_DOUBLE_EQ(m.bin_kernels[1], 80);
  // A share's variance is s (1 - s) / n: 0.75 * 0.25 / 40 for the first bin.
  std::vector<double> g(m.parameter_count(), 0.0);
  g[2] = 1.0;
  EXPECT_NEAR(m.parameter_variance(g), 0.75 * 0.25 / 40, 1e-12);
  const std::string path = testing::TempDir() + "visibility_uncertainty.yaml";
  save_visibility_model(path, m);
  const VisibilityModel back = load_visibility_model(path);
  EXPECT_EQ(back.bin_kernels, m.bin_kernels);
  EXPECT_NEAR(back.parameter_variance(g), m.parameter_variance(g), 1e-15);
  EXPECT_NEAR(back.var_slope, m.var_slope, 1e-12 * m.var_slope);
  std::remove(path.c_str());
}

TEST(VisibilityModel, KernelsOfOneFrameAreOneDraw) {
  // Bins [1, 2) and [2, 3). 40 frames, each with one kernel in each bin, both
  // seen or both hidden (30 frames seen): s = 0.75 in both bins.
  std::vector<VisibilitySample> paired;
  for (int f = 0; f < 40; ++f) {
    paired.push_back({1.5, f < 30, f});
    paired.push_back({2.5, f < 30, f});
  }
  const VisibilityModel m = fit_visibility_model(paired, 1.0, 20, VisibilityShape::binned);
  ASSERT_EQ(m.bin_share_covariance.size(), 4u);
  // By hand: e = 0.25 (seen) or -0.75 (hidden) per bin and frame;
  // cov = (30 * 0.0625 + 10 * 0.5625) / 40^2 = 0.0046875 on and off the diagonal.
  for (double c : m.bin_share_covariance) EXPECT_NEAR(c, 0.0046875, 1e-12);
  std::vector<double> diff(m.parameter_count(), 0.0);
  diff[2] = 1.0, diff[3] = -1.0;
  EXPECT_NEAR(m.parameter_variance(diff), 0.0, 1e-12);  // the shares move together
  std::vector<double> sum(m.parameter_count(), 0.0);
  sum[2] = 1.0, sum[3] = 1.0;
  EXPECT_NEAR(m.parameter_variance(sum), 4 * 0.0046875, 1e-12);
  // Without groups the same labels are independent: binomial, no covariance.
  std::vector<VisibilitySample> loose;
  for (const VisibilitySample& s : paired) loose.push_back({s.length_mm, s.visible});
  const VisibilityModel b = fit_visibility_model(loose, 1.0, 20, VisibilityShape::binned);
  EXPECT_NEAR(b.parameter_variance(diff), 2 * 0.75 * 0.25 / 40, 1e-12);
  // Two kernels per frame in one bin, always alike: twice the binomial variance.
  std::vector<VisibilitySample> twins;
  for (int f = 0; f < 20; ++f)
    for (int k = 0; k < 2; ++k) twins.push_back({1.5, f < 15, f}), twins.push_back({2.5, k == 0, 100 + 2 * f + k});
  const VisibilityModel t = fit_visibility_model(twins, 1.0, 20, VisibilityShape::binned);
  std::vector<double> first(t.parameter_count(), 0.0);
  first[2] = 1.0;
  EXPECT_NEAR(t.parameter_variance(first), 2 * 0.75 * 0.25 / 40, 1e-12);
}

// Found by fuzz_visibility_model (docs/robustness.md): bins of no width or at
// no position made p_visible cast an infinite bin index to an integer.
TEST(VisibilityModel, AFileWithBinsOfNoSizeIsRefusedNamingTheFile) {
  const std::string path = testing::TempDir() + "visibility_bad_bins.yaml";
  for (const char* bins : {"bin_mm: 1.0e-300\nfirst_bin_centre_mm: 1.\n", "bin_mm: 0.25\nfirst_bin_centre_mm: .Nan\n",
                           "bin_mm: -1.\nfirst_bin_centre_mm: 1.\n"}) {
    {
      FILE* f = std::fopen(path.c_str(), "w");
      ASSERT_NE(f, nullptr);
      std::fprintf(f, "%%YAML:1.0\n---\nversion: 1\nintercept: 0.9\nslope: -0.05\n%sbin_shares: [ 0.9, 0.8 ]\n", bins);
      std::fclose(f);
    }
    try {
      load_visibility_model(path);
      ADD_FAILURE() << "accepted: " << bins;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("bin_mm"), std::string::npos) << what;
    }
  }
  std::remove(path.c_str());
}

TEST(VisibilityModel, ALengthFarOutsideTheBinsTakesTheLine) {
  VisibilityModel m;
  m.intercept = 0.9;
  m.slope = -0.05;
  m.bin_mm = 0.001;
  m.first_bin_centre_mm = -1e300;
  m.bin_shares = {0.5, 0.5};
  EXPECT_DOUBLE_EQ(m.p_visible(2.0), 0.8);  // 0.9 - 0.05 * 2: the bins are 1e303 bins away
}

// Like the mass model's (found by fuzz_mass_model): a top level that is not a
// map, and a covariance matrix whose header declares more values than it has.
TEST(VisibilityModel, AFileThatIsNotAMapOrDeclaresAHugeMatrixIsRefusedNamingTheFile) {
  const std::string path = testing::TempDir() + "visibility_hostile.yaml";
  const char* texts[] = {
      "%YAML:1.0\n---\n- version: 1\n",
      "%YAML:1.0\n---\nversion: 1\nintercept: 0.9\nslope: -0.05\nbin_mm: 1.\nfirst_bin_centre_mm: 1.\n"
      "bin_shares: [ 0.9, 0.8 ]\nbin_share_covariance: !!opencv-matrix\n  rows: 2147483647\n  cols: 2\n  dt: d\n"
      "  data: [ 1., 0., 0., 1. ]\n"};
  const char* expected[] = {"is not a visibility model", "'bin_share_covariance' declares 2147483647 x 2 x 1"};
  for (int i = 0; i < 2; ++i) {
    {
      FILE* f = std::fopen(path.c_str(), "w");
      ASSERT_NE(f, nullptr);
      std::fputs(texts[i], f);
      std::fclose(f);
    }
    try {
      load_visibility_model(path);
      ADD_FAILURE() << "accepted: " << texts[i];
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(expected[i]), std::string::npos) << what;
    }
  }
  std::remove(path.c_str());
}

// Found by fuzz_visibility_model: kernels: 1.8e308 was cast to size_t
// (undefined behaviour, UBSan's float-cast-overflow).
TEST(VisibilityModel, AKernelCountBeyondAnyCountIsRefused) {
  const std::string path = testing::TempDir() + "visibility_kernels.yaml";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("%YAML:1.0\n---\nversion: 1\nintercept: 0.9\nslope: -0.05\nkernels: 1.79769e+308\n", f);
    std::fclose(f);
  }
  try {
    load_visibility_model(path);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("'kernels' must be a count"), std::string::npos) << what;
  }
  std::remove(path.c_str());
}
