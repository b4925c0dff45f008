#include "knn_feature_model.h"

#include <stdexcept>
#include <string>

#include "prop_estimator.h"

namespace rice {

KnnFeatureModel::KnnFeatureModel(const LabelledVectors& training, const KnnModelParams& params)
    : training_(training), index_(training), k_(params.k), omega_(params.omega) {
  if (!(omega_ > 0.0 && omega_ < 1.0)) throw std::invalid_argument("K-NN model: Omega must be in (0, 1)");
  const std::vector<Neighbourhood> loo = leave_one_out_neighbourhoods(index_, k_);
  wprop_weights_ = fit_wprop_weights(loo, training_.labels, training_.num_classes, omega_, params.wprop);
  tables_ = build_knn_tables(loo, training_.labels, training_.num_classes, k_, params.tables);
}

KnnFeatureModel::KnnFeatureModel(const LabelledVectors& training, int k, double omega,
                                 std::vector<double> wprop_weights, KnnTables tables)
    : training_(training), index_(training), k_(k), omega_(omega), wprop_weights_(std::move(wprop_weights)),
      tables_(std::move(tables)) {
  if (!(omega_ > 0.0 && omega_ < 1.0)) throw std::invalid_argument("K-NN model: Omega must be in (0, 1)");
  if (k_ < 1 || static_cast<size_t>(k_) > training_.size())
    throw std::invalid_argument("K-NN model: K = " + std::to_string(k_) + " does not fit " +
                                std::to_string(training_.size()) + " training vectors");
  if (wprop_weights_.size() != training_.size())
    throw std::invalid_argument("K-NN model: " + std::to_string(wprop_weights_.size()) + " WPROP weights for " +
                                std::to_string(training_.size()) + " training vectors");
  for (double g : wprop_weights_)
    if (!(g > 0.0 && g < 1.0)) throw std::invalid_argument("K-NN model: a WPROP weight is outside (0, 1)");
  validate(tables_);
  if (tables_.k != k_ || tables_.num_classes != training_.num_classes)
    throw std::invalid_argument("K-NN model: the tables were built for another K or class count");
}

Posterior KnnFeatureModel::posterior(const Neighbourhood& nb, KnnEstimator estimator) const {
  switch (estimator) {
    case KnnEstimator::prop: return prop_posterior(nb, omega_);
    case KnnEstimator::wprop: return wprop_posterior(nb, wprop_weights_, omega_);
    default: return tabulated_posterior(tables_, estimator, nb, omega_);
  }
}

Posterior KnnFeatureModel::posterior(const float* query, KnnEstimator estimator, int k,
                                     Neighbourhood* neighbourhood) const {
  const int use_k = k == 0 ? k_ : k;
  if (use_k != k_ && estimator != KnnEstimator::prop && estimator != KnnEstimator::wprop)
    throw std::invalid_argument(std::string(to_string(estimator)) + " was tabulated for K = " + std::to_string(k_) +
                                "; it cannot be used with K = " + std::to_string(use_k) +
                                " (retrain the model with that K)");
  Neighbourhood nb = index_.find(query, use_k);
  Posterior p = posterior(nb, estimator);
  if (neighbourhood) *neighbourhood = std::move(nb);
  return p;
}

Posterior KnnFeatureModel::posterior(const std::vector<double>& query, KnnEstimator estimator, int k) const {
  if (static_cast<int>(query.size()) != dim())
    throw std::invalid_argument("K-NN model: query of size " + std::to_string(query.size()) + " for dimension " +
                                std::to_string(dim()));
  std::vector<float> q(query.begin(), query.end());
  return posterior(q.data(), estimator, k);
}

}  // namespace rice
