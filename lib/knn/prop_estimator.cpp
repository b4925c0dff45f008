#include "prop_estimator.h"

#include <stdexcept>

namespace rice {

Posterior neighbour_proportions(const Neighbourhood& neighbourhood) {
  if (neighbourhood.nearest.empty() || neighbourhood.votes.empty())
    throw std::invalid_argument("K-NN estimator: empty neighbourhood");
  const double k = static_cast<double>(neighbourhood.nearest.size());
  Posterior p(neighbourhood.votes.size());
  for (size_t j = 0; j < p.size(); ++j) p[j] = neighbourhood.votes[j] / k;
  return p;
}

Posterior prop_posterior(const Neighbourhood& neighbourhood, double omega) {
  return with_model_failure(neighbour_proportions(neighbourhood), omega);
}

}  // namespace rice
