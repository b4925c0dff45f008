#include "wprop_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rice {

namespace {

double sigmoid(double w) { return 1.0 / (1.0 + std::exp(-w)); }

void check_omega(double omega) {
  if (!(omega > 0.0 && omega < 1.0)) throw std::invalid_argument("WPROP: Omega must be in (0, 1)");
}

// (1 - omega) A / S + omega / C for the probe's own label.
double probe_probability(const Neighbourhood& nb, int label, const std::vector<double>& g, double omega,
                         double classes, double* a_out, double* s_out) {
  double a = 0.0, s = 0.0;
  for (const Neighbour& n : nb.nearest) {
    const double gk = g[n.index];
    s += gk;
    if (n.label == label) a += gk;
  }
  if (a_out) *a_out = a;
  if (s_out) *s_out = s;
  return (1.0 - omega) * a / s + omega / classes;
}

}  // namespace

double wprop_log_likelihood(const std::vector<Neighbourhood>& loo, const std::vector<int>& labels,
                            const std::vector<double>& g, double omega) {
  double ll = 0.0;
  const double classes = loo.empty() ? 1.0 : static_cast<double>(loo.front().votes.size());
  for (size_t i = 0; i < loo.size(); ++i)
    ll += std::log(probe_probability(loo[i], labels[i], g, omega, classes, nullptr, nullptr));
  return ll;
}

std::vector<double> fit_wprop_weights(const std::vector<Neighbourhood>& loo, const std::vector<int>& labels,
                                      int num_classes, double omega, const WpropParams& params) {
  check_omega(omega);
  if (params.max_iterations < 0 || !(params.initial_step > 0.0) || !(params.tolerance >= 0.0))
    throw std::invalid_argument("WPROP: max_iterations >= 0, initial_step > 0 and tolerance >= 0 are required");
  if (loo.size() != labels.size() || num_classes < 1)
    throw std::invalid_argument("WPROP: one neighbourhood per training vector is required");
  const size_t n = labels.size();
  const double classes = static_cast<double>(num_classes);
  std::vector<double> w(n, 0.0), g(n, 0.5), grad(n), w_try(n), g_try(n);
  double ll = wprop_log_likelihood(loo, labels, g, omega);
  double step = params.initial_step;
  for (int it = 0; it < params.max_iterations; ++it) {
    std::fill(grad.begin(), grad.end(), 0.0);
    for (size_t i = 0; i < n; ++i) {
      double a = 0.0, s = 0.0;
      const double p = probe_probability(loo[i], labels[i], g, omega, classes, &a, &s);
      for (const Neighbour& nb : loo[i].nearest) {
        const double same = nb.label == labels[i] ? 1.0 : 0.0;
        const double dp_dg = (1.0 - omega) * (same * s - a) / (s * s);
        const double gk = g[nb.index];
        grad[nb.index] += dp_dg / p * gk * (1.0 - gk);
      }
    }
    // Backtracking: halve the step until the likelihood rises.
    bool improved = false;
    while (step > 1e-12) {
      for (size_t k = 0; k < n; ++k) {
        w_try[k] = w[k] + step * grad[k];
        g_try[k] = sigmoid(w_try[k]);
      }
      const double ll_try = wprop_log_likelihood(loo, labels, g_try, omega);
      if (ll_try > ll) {
        const double gain = ll_try - ll;
        w.swap(w_try);
        g.swap(g_try);
        ll = ll_try;
        step *= 1.5;
        improved = gain > params.tolerance * std::abs(ll);
        break;
      }
      step *= 0.5;
    }
    if (!improved) break;
  }
  return g;
}

std::vector<double> fit_wprop_weights(const KnnIndex& index, int k, double omega, const WpropParams& params) {
  std::vector<int> labels(index.size());
  for (size_t i = 0; i < index.size(); ++i) labels[i] = index.label(i);
  return fit_wprop_weights(leave_one_out_neighbourhoods(index, k), labels, index.num_classes(), omega, params);
}

Posterior wprop_posterior(const Neighbourhood& neighbourhood, const std::vector<double>& g, double omega) {
  if (neighbourhood.nearest.empty()) throw std::invalid_argument("WPROP: empty neighbourhood");
  Posterior p(neighbourhood.votes.size(), 0.0);
  double s = 0.0;
  for (const Neighbour& n : neighbourhood.nearest) {
    if (n.index >= g.size()) throw std::invalid_argument("WPROP: weights do not cover the training set");
    p[static_cast<size_t>(n.label)] += g[n.index];
    s += g[n.index];
  }
  for (double& v : p) v /= s;
  return with_model_failure(p, omega);
}

}  // namespace rice
