#include "posterior_combination.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rice {

Posterior combine_posteriors(const std::vector<Posterior>& per_feature_space) {
  if (per_feature_space.empty()) throw std::invalid_argument("combine_posteriors: no posteriors to combine");
  const size_t c = per_feature_space.front().size();
  if (c == 0) throw std::invalid_argument("combine_posteriors: no classes");
  std::vector<double> log_sum(c, 0.0);
  for (const Posterior& p : per_feature_space) {
    if (p.size() != c) throw std::invalid_argument("combine_posteriors: posteriors have different numbers of classes");
    for (size_t j = 0; j < c; ++j) {
      if (!(p[j] > 0.0) || !std::isfinite(p[j]))
        throw std::invalid_argument("combine_posteriors: a probability is not positive and finite");
      log_sum[j] += std::log(p[j]);
    }
  }
  const double top = *std::max_element(log_sum.begin(), log_sum.end());
  Posterior out(c);
  double z = 0.0;
  for (size_t j = 0; j < c; ++j) z += out[j] = std::exp(log_sum[j] - top);
  for (double& v : out) v /= z;
  return out;
}

}  // namespace rice
