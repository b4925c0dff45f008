// PROP, the standard proportional K-NN posterior estimator [100] (eq. 2.38).
#pragma once

#include "neighbours.h"
#include "posterior.h"

namespace rice {

// K_i(j) / K for each class j, before the model-failure share.
Posterior neighbour_proportions(const Neighbourhood& neighbourhood);

// Eq. 2.38: (1 - omega) K_i(j) / K + omega / C.
Posterior prop_posterior(const Neighbourhood& neighbourhood, double omega = kModelFailureOmega);

}  // namespace rice
