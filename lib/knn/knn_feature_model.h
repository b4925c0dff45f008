// One feature space's K-NN posterior estimator, trained: the training vectors,
// the WPROP weights and the tabulated statistics, ready to estimate the class
// posterior of a query by any estimator of §2.6.3 and §5.1.
#pragma once

#include <vector>

#include "estimator_kind.h"
#include "neighbours.h"
#include "posterior.h"
#include "tabulated_estimators.h"
#include "wprop_estimator.h"

namespace rice {

struct KnnModelParams {
  int k = 3;                          // §5.1.6 Exp. 5.1: K = 3
  double omega = kModelFailureOmega;  // §5.1.6: Omega = 0.01
  KnnTableParams tables;
  WpropParams wprop;
};

class KnnFeatureModel {
 public:
  KnnFeatureModel() = default;
  // Trains on the set: leave-one-out neighbourhoods, WPROP weights, tables.
  // Throws std::invalid_argument for an invalid set or parameters (K must be
  // below the set's size, omega in (0, 1)).
  KnnFeatureModel(const LabelledVectors& training, const KnnModelParams& params);
  // A model from stored parts (a model file). Throws std::invalid_argument
  // when they do not fit together.
  KnnFeatureModel(const LabelledVectors& training, int k, double omega, std::vector<double> wprop_weights,
                  KnnTables tables);

  // The posterior of query (dim() values) by estimator. k = 0 uses the
  // model's K; another K is allowed for PROP and WPROP only (the tables hold
  // statistics of the model's K): std::invalid_argument otherwise. If
  // neighbourhood is not null it receives the query's neighbourhood.
  Posterior posterior(const float* query, KnnEstimator estimator, int k = 0,
                      Neighbourhood* neighbourhood = nullptr) const;
  Posterior posterior(const std::vector<double>& query, KnnEstimator estimator, int k = 0) const;
  // The posterior of an already found neighbourhood (of this model's index).
  Posterior posterior(const Neighbourhood& neighbourhood, KnnEstimator estimator) const;

  const LabelledVectors& training() const { return training_; }
  const KnnIndex& index() const { return index_; }
  int k() const { return k_; }
  double omega() const { return omega_; }
  int dim() const { return training_.dim; }
  int num_classes() const { return training_.num_classes; }
  const std::vector<double>& wprop_weights() const { return wprop_weights_; }
  const KnnTables& tables() const { return tables_; }

 private:
  LabelledVectors training_;
  KnnIndex index_;
  int k_ = 0;
  double omega_ = kModelFailureOmega;
  std::vector<double> wprop_weights_;
  KnnTables tables_;
};

}  // namespace rice
