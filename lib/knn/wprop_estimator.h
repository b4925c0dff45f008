// WPROP, Atiya's weighted K-NN posterior estimator [101] as §2.6.3 describes
// it (eq. 2.39): each training vector y_k has an unconstrained weight w_k,
// g_k = 1 / (1 + exp(-w_k)) in (0, 1), and the weights maximise the
// leave-one-out likelihood of the training set, found by gradient ascent.
//
// Departure from eq. 2.39 as printed: the printed form multiplies the
// weighted vote by K_i(j) / K, which does not sum to 1 over the classes. Here
// the weighted vote is normalised, which is Atiya's estimator and reduces to
// PROP when all weights are equal:
//   p(j) = (1 - Omega) sum_{k in N} g_k [y_k = j] / sum_{k in N} g_k + Omega / C.
#pragma once

#include <vector>

#include "neighbours.h"
#include "posterior.h"

namespace rice {

struct WpropParams {
  int max_iterations = 500;      // gradient-ascent steps (no thesis value)
  double initial_step = 1.0;     // step on w; halved whenever a step would lower the likelihood
  double tolerance = 1e-10;      // stop when a step gains less than this share of |log likelihood|
};

// The fitted g_k of every training vector (initial w = 0, g = 1/2: PROP).
// The leave-one-out neighbourhoods of the training set are found once (they
// do not depend on the weights). Throws std::invalid_argument for invalid
// parameters, omega outside (0, 1), or k >= the training set size.
std::vector<double> fit_wprop_weights(const KnnIndex& index, int k, double omega = kModelFailureOmega,
                                      const WpropParams& params = {});

// The same from neighbourhoods already found (leave-one-out, one per
// training vector, in training order).
std::vector<double> fit_wprop_weights(const std::vector<Neighbourhood>& loo_neighbourhoods,
                                      const std::vector<int>& labels, int num_classes, double omega,
                                      const WpropParams& params = {});

// The normalised weighted vote of the neighbourhood with weights g (one per
// training vector), then the model-failure share.
Posterior wprop_posterior(const Neighbourhood& neighbourhood, const std::vector<double>& g,
                          double omega = kModelFailureOmega);

// The leave-one-out log likelihood the fit maximises (for tests and reports).
double wprop_log_likelihood(const std::vector<Neighbourhood>& loo_neighbourhoods, const std::vector<int>& labels,
                            const std::vector<double>& g, double omega);

}  // namespace rice
