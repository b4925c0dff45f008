#include "knn/knn_feature_model.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "knn/prop_estimator.h"

using namespace rice;

namespace {
LabelledVectors six() {
  LabelledVectors s;
  const double x[] = {0, 1, 3, 4, 6, 7};
  for (int i = 0; i < 6; ++i) s.add({x[i]}, i / 3);
  return s;
}
}  // namespace

TEST(KnnFeatureModel, TrainsTablesAndWeightsForItsK) {
  KnnModelParams p;
  p.k = 2;
  p.tables.distance_bins = 2;
  const KnnFeatureModel m(six(), p);
  EXPECT_EQ(m.tables().k, 2);
  EXPECT_EQ(m.tables().vote_total, (std::vector<double>{2, 4}));  // see test_tabulated_estimators.cpp
  EXPECT_EQ(m.wprop_weights().size(), 6u);
  // PROP at 3.4: neighbours 2 A, 3 B.
  EXPECT_NEAR(m.posterior(std::vector<double>{3.4}, KnnEstimator::prop)[0], 0.5, 1e-12);
  // RANK through the model is the table's.
  EXPECT_NEAR(m.posterior(std::vector<double>{3.4}, KnnEstimator::rank)[0], 0.99 * 4 / 6 + 0.005, 1e-12);
}

TEST(KnnFeatureModel, OtherKOnlyForUntabulatedEstimators) {
  KnnModelParams p;
  p.k = 2;
  const KnnFeatureModel m(six(), p);
  // K = 3 at 3.4: 2 A, 3 B, 1 A.
  EXPECT_NEAR(m.posterior(std::vector<double>{3.4}, KnnEstimator::prop, 3)[0], 0.99 * 2 / 3 + 0.005, 1e-12);
  EXPECT_THROW(m.posterior(std::vector<double>{3.4}, KnnEstimator::rank, 3), std::invalid_argument);
  EXPECT_THROW(m.posterior(std::vector<double>{3.4, 1.0}, KnnEstimator::prop), std::invalid_argument);
}

TEST(KnnFeatureModel, RebuildsFromStoredParts) {
  KnnModelParams p;
  p.k = 2;
  const KnnFeatureModel m(six(), p);
  const KnnFeatureModel copy(m.training(), m.k(), m.omega(), m.wprop_weights(), m.tables());
  for (KnnEstimator e : all_knn_estimators())
    EXPECT_EQ(copy.posterior(std::vector<double>{2.2}, e), m.posterior(std::vector<double>{2.2}, e)) << to_string(e);
  EXPECT_THROW(KnnFeatureModel(m.training(), 3, m.omega(), m.wprop_weights(), m.tables()), std::invalid_argument);
  EXPECT_THROW(KnnFeatureModel(m.training(), 2, m.omega(), {0.5}, m.tables()), std::invalid_argument);
}
