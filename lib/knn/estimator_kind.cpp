#include "estimator_kind.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace rice {

const char* to_string(KnnEstimator e) {
  switch (e) {
    case KnnEstimator::prop: return "PROP";
    case KnnEstimator::wprop: return "WPROP";
    case KnnEstimator::votingsplit: return "VOTINGSPLIT";
    case KnnEstimator::rank: return "RANK";
    case KnnEstimator::distance: return "DISTANCE";
    case KnnEstimator::confmat: return "CONFMAT";
    case KnnEstimator::distance_votingsplit: return "DISTANCE+VOTINGSPLIT";
    case KnnEstimator::rank_votingsplit: return "RANK+VOTINGSPLIT";
    case KnnEstimator::confmat_rank: return "CONFMAT+RANK";
    case KnnEstimator::confmat_rank_votingsplit: return "CONFMAT+RANK+VOTINGSPLIT";
  }
  return "?";
}

const char* summary(KnnEstimator e) {
  switch (e) {
    case KnnEstimator::prop: return "neighbour proportions (eq. 2.38)";
    case KnnEstimator::wprop: return "Atiya's weighted neighbours (eq. 2.39)";
    case KnnEstimator::votingsplit: return "table of votes split by distance (§5.1.1)";
    case KnnEstimator::rank: return "table by neighbour rank (§5.1.2)";
    case KnnEstimator::distance: return "table by neighbour distance (§5.1.3)";
    case KnnEstimator::confmat: return "confusion matrix (§5.1.4)";
    case KnnEstimator::distance_votingsplit:
    case KnnEstimator::rank_votingsplit:
    case KnnEstimator::confmat_rank:
    case KnnEstimator::confmat_rank_votingsplit: return "combined tables (§5.1.5)";
  }
  return "?";
}

const char* nick(KnnEstimator e) {
  switch (e) {
    case KnnEstimator::prop: return "prop";
    case KnnEstimator::wprop: return "wprop";
    case KnnEstimator::votingsplit: return "votingsplit";
    case KnnEstimator::rank: return "rank";
    case KnnEstimator::distance: return "distance";
    case KnnEstimator::confmat: return "confmat";
    case KnnEstimator::distance_votingsplit: return "distance-votingsplit";
    case KnnEstimator::rank_votingsplit: return "rank-votingsplit";
    case KnnEstimator::confmat_rank: return "confmat-rank";
    case KnnEstimator::confmat_rank_votingsplit: return "confmat-rank-votingsplit";
  }
  return "?";
}

const std::vector<KnnEstimator>& all_knn_estimators() {
  static const std::vector<KnnEstimator> all = {
      KnnEstimator::prop,         KnnEstimator::wprop,           KnnEstimator::distance_votingsplit,
      KnnEstimator::confmat,      KnnEstimator::rank,            KnnEstimator::rank_votingsplit,
      KnnEstimator::confmat_rank, KnnEstimator::confmat_rank_votingsplit, KnnEstimator::votingsplit,
      KnnEstimator::distance};
  return all;
}

KnnEstimator knn_estimator_from_string(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  std::replace(lower.begin(), lower.end(), '+', '-');
  std::string names;
  for (KnnEstimator e : all_knn_estimators()) {
    if (lower == nick(e)) return e;
    names += std::string(names.empty() ? "" : ", ") + to_string(e);
  }
  throw std::invalid_argument("unknown K-NN estimator '" + name + "' (expected one of " + names + ")");
}

}  // namespace rice
