#include "knn/wprop_estimator.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "knn/prop_estimator.h"

using namespace rice;

namespace {
LabelledVectors line(const std::vector<double>& x, const std::vector<int>& labels) {
  LabelledVectors s;
  for (size_t i = 0; i < x.size(); ++i) s.add({x[i]}, labels[i]);
  return s;
}
}  // namespace

// p(j) = (1 - Omega) sum g_k [y_k = j] / sum g_k + Omega / C, by hand.
TEST(WpropEstimator, NormalisedWeightedVote) {
  Neighbourhood nb;
  nb.nearest = {{0, 0, 1.0}, {1, 1, 2.0}};
  nb.votes = {1, 1};
  const Posterior p = wprop_posterior(nb, {0.9, 0.3}, 0.01);
  EXPECT_NEAR(p[0], 0.99 * 0.75 + 0.005, 1e-12);
  EXPECT_NEAR(p[1], 0.99 * 0.25 + 0.005, 1e-12);
  // Equal weights: PROP.
  const Posterior equal = wprop_posterior(nb, {0.4, 0.4}, 0.01);
  EXPECT_NEAR(equal[0], prop_posterior(nb, 0.01)[0], 1e-15);
  EXPECT_THROW(wprop_posterior(nb, {0.4}, 0.01), std::invalid_argument);
}

// Training set 0 (A), 1 (A), 2 (B), K = 2. Leave-one-out: the probe at 0 sees
// {1 A, 2 B}, the probe at 1 sees {0 A, 2 B}, the probe at 2 sees only A's.
// The likelihood log(.99 g1/(g1+g2) + .005) + log(.99 g0/(g0+g2) + .005) + const
// grows without bound as g2 -> 0: the fit must drive the weight of the lone B
// far below the A weights, and the leave-one-out posteriors of the A probes
// towards 0.995.
TEST(WpropEstimator, FitDownWeightsTheVectorThatMisleadsItsNeighbours) {
  const KnnIndex index(line({0, 1, 2}, {0, 0, 1}));
  const std::vector<double> g = fit_wprop_weights(index, 2, 0.01);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_LT(g[2], 0.01 * g[0]);
  EXPECT_LT(g[2], 0.01 * g[1]);
  const auto loo = leave_one_out_neighbourhoods(index, 2);
  EXPECT_GT(wprop_posterior(loo[0], g, 0.01)[0], 0.98);
  const double ll_fit = wprop_log_likelihood(loo, {0, 0, 1}, g, 0.01);
  const double ll_prop = wprop_log_likelihood(loo, {0, 0, 1}, {0.5, 0.5, 0.5}, 0.01);
  EXPECT_NEAR(ll_prop, 2 * std::log(0.5) + std::log(0.005), 1e-12);
  EXPECT_GT(ll_fit, ll_prop);
  EXPECT_NEAR(ll_fit, 2 * std::log(0.995) + std::log(0.005), 0.02);
}

TEST(WpropEstimator, ZeroIterationsIsProp) {
  const KnnIndex index(line({0, 1, 2, 3}, {0, 0, 1, 1}));
  WpropParams p;
  p.max_iterations = 0;
  for (double g : fit_wprop_weights(index, 2, 0.01, p)) EXPECT_EQ(g, 0.5);
}

TEST(WpropEstimator, RefusesBadParameters) {
  const KnnIndex index(line({0, 1, 2}, {0, 0, 1}));
  EXPECT_THROW(fit_wprop_weights(index, 3, 0.01), std::invalid_argument);
  EXPECT_THROW(fit_wprop_weights(index, 1, 1.0), std::invalid_argument);
  WpropParams p;
  p.initial_step = 0;
  EXPECT_THROW(fit_wprop_weights(index, 1, 0.01, p), std::invalid_argument);
}
