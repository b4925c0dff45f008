#include "posterior.h"

#include <cmath>
#include <stdexcept>

namespace rice {

Posterior with_model_failure(const Posterior& proportions, double omega) {
  if (proportions.empty()) throw std::invalid_argument("posterior: no classes");
  if (!(omega > 0.0 && omega < 1.0)) throw std::invalid_argument("posterior: Omega must be in (0, 1)");
  double sum = 0.0;
  for (double p : proportions) {
    if (!(p >= 0.0) || !std::isfinite(p)) throw std::invalid_argument("posterior: a proportion is negative or not finite");
    sum += p;
  }
  if (std::abs(sum - 1.0) > 1e-9) throw std::invalid_argument("posterior: proportions do not sum to 1");
  const double c = static_cast<double>(proportions.size());
  Posterior out(proportions.size());
  for (size_t j = 0; j < out.size(); ++j) out[j] = (1.0 - omega) * proportions[j] / sum + omega / c;
  return out;
}

int posterior_decision(const Posterior& posterior, const std::vector<int>& tie_break_order) {
  if (posterior.empty()) throw std::invalid_argument("posterior_decision: no classes");
  double best = posterior[0];
  for (double p : posterior) best = std::max(best, p);
  const auto is_max = [&](int j) {
    return j >= 0 && static_cast<size_t>(j) < posterior.size() && posterior[static_cast<size_t>(j)] >= best - 1e-12;
  };
  for (int j : tie_break_order)
    if (is_max(j)) return j;
  for (size_t j = 0; j < posterior.size(); ++j)
    if (is_max(static_cast<int>(j))) return static_cast<int>(j);
  return 0;
}

}  // namespace rice
