// Ten-fold cross-validation of the K-NN posterior estimators over one or more
// feature spaces combined by eq. 2.37, as in §5.1.6 (Tables 5.1-5.4): mean
// log posterior of the true class (LP, eq. 2.36), accuracy, mean precision
// and mean recall.
#pragma once

#include <vector>

#include "knn/estimator_kind.h"
#include "knn/knn_feature_model.h"
#include "knn/neighbours.h"

namespace rice {

struct CrossValidationParams {
  int folds = 10;        // §5.1.6: ten-fold
  KnnModelParams model;  // K, Omega, tables, WPROP fit
};

// Fold of every row (-1: left out). "Equal class sizes" (§5.1.6: equal
// priors): every class keeps as many rows as the smallest class has, its
// first ones in row order; the r-th kept row of a class goes to fold r mod
// folds, so every fold holds the same share of each class. Throws
// std::invalid_argument for folds < 2 or a class with fewer rows than folds.
std::vector<int> stratified_folds(const std::vector<int>& labels, int num_classes, int folds);

struct CrossValidationScore {
  KnnEstimator estimator = KnnEstimator::prop;
  std::vector<int> features;  // indices of the feature spaces combined
  double lp = 0.0;            // mean natural log posterior of the true class over the test rows (eq. 2.36 / m)
  double acc = 0.0;           // % of test rows whose decision is their class
  double pre = 0.0;           // mean over classes of the precision, % (a class never decided counts 0)
  double rec = 0.0;           // mean over classes of the recall, %
  size_t tests = 0;           // test rows (each row is tested once)
};

// For every estimator and every combination of feature spaces (indices into
// spaces), pooled over the folds. The spaces hold the same rows in the same
// order (same labels); each fold trains one KnnFeatureModel per space on the
// other folds. The decision is the posterior's largest class, ties broken by
// the labels of the nearest neighbours (first feature space of the
// combination first). Throws std::invalid_argument for spaces that disagree,
// an empty or out-of-range combination, or invalid parameters.
std::vector<CrossValidationScore> cross_validate(const std::vector<LabelledVectors>& spaces,
                                                 const std::vector<std::vector<int>>& combinations,
                                                 const std::vector<KnnEstimator>& estimators,
                                                 const CrossValidationParams& params);

}  // namespace rice
