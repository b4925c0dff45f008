// The K-NN posterior estimators of §2.6.3 and §5.1, by name.
#pragma once

#include <string>
#include <vector>

namespace rice {

enum class KnnEstimator {
  prop,                      // eq. 2.38 [100]
  wprop,                     // eq. 2.39, Atiya [101]
  votingsplit,               // §5.1.1
  rank,                      // §5.1.2
  distance,                  // §5.1.3
  confmat,                   // §5.1.4
  distance_votingsplit,      // §5.1.5 (1)
  rank_votingsplit,          // §5.1.5 (2)
  confmat_rank,              // §5.1.5 (3)
  confmat_rank_votingsplit,  // §5.1.5 (4)
};

// The thesis's name, e.g. "RANK+VOTINGSPLIT".
const char* to_string(KnnEstimator estimator);
// What the estimator is, in a few words (the element's enum descriptions).
const char* summary(KnnEstimator estimator);
// A lower-case name with '-' for '+', e.g. "rank-votingsplit" (GEnum nick).
const char* nick(KnnEstimator estimator);
// Either form, any case; throws std::invalid_argument listing the names.
KnnEstimator knn_estimator_from_string(const std::string& name);
// Every estimator in the order of Tables 5.1 and 5.2 (then VOTINGSPLIT and
// DISTANCE, which the tables do not show alone).
const std::vector<KnnEstimator>& all_knn_estimators();

}  // namespace rice
