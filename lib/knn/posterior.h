// A class posterior (§2.6.3, eq. 2.35): the model-failure share Omega that
// keeps every class possible (eq. 2.38), and the discrete decision.
#pragma once

#include <vector>

namespace rice {

using Posterior = std::vector<double>;  // one probability per class, summing to 1

constexpr double kModelFailureOmega = 0.01;  // §5.1.6: Omega = 0.01 in every experiment

// (1 - omega) * proportions + omega / C: a proper distribution with no zeros
// when 0 < omega < 1. Throws std::invalid_argument for an empty vector, a
// negative or non-finite entry, entries that do not sum to 1 (within 1e-9),
// or omega outside (0, 1).
Posterior with_model_failure(const Posterior& proportions, double omega);

// The class of highest probability; among classes within 1e-12 of the
// maximum, the first of tie_break_order that is one of them (e.g. the labels
// of the nearest neighbours, nearest first), else the lowest class index.
int posterior_decision(const Posterior& posterior, const std::vector<int>& tie_break_order = {});

}  // namespace rice
