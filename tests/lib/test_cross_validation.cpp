#include "eval/cross_validation.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(CrossValidation, EqualClassSizesAndStratifiedFolds) {
  // Class 0 has 5 rows, class 1 has 3: each keeps 3, the r-th in fold r mod 3.
  const std::vector<int> labels = {0, 1, 0, 0, 1, 0, 1, 0};
  const std::vector<int> fold = stratified_folds(labels, 2, 3);
  EXPECT_EQ(fold, (std::vector<int>{0, 0, 1, 2, 1, -1, 2, -1}));
  EXPECT_THROW(stratified_folds(labels, 2, 4), std::invalid_argument);
  EXPECT_THROW(stratified_folds(labels, 2, 1), std::invalid_argument);
}

namespace {
// Two classes of 20 rows far apart: every K = 3 neighbourhood is unanimous.
LabelledVectors separated() {
  LabelledVectors s;
  for (int i = 0; i < 20; ++i) {
    s.add({0.1 * i}, 0);
    s.add({100.0 + 0.1 * i}, 1);
  }
  return s;
}
}  // namespace

TEST(CrossValidation, SeparatedClassesScorePerfectly) {
  const auto scores = cross_validate({separated()}, {{0}}, {KnnEstimator::prop, KnnEstimator::rank}, {});
  ASSERT_EQ(scores.size(), 2u);
  for (const auto& s : scores) {
    EXPECT_EQ(s.tests, 40u);
    EXPECT_DOUBLE_EQ(s.acc, 100.0);
    EXPECT_DOUBLE_EQ(s.pre, 100.0);
    EXPECT_DOUBLE_EQ(s.rec, 100.0);
  }
  // PROP: 0.99 * 3/3 + 0.01/2 for the right class, every time.
  EXPECT_NEAR(scores[0].lp, std::log(0.995), 1e-12);
}

// The same evidence twice, combined by eq. 2.37: p^2 / (p^2 + (1 - p)^2).
TEST(CrossValidation, CombinesFeatureSpacesByEquation237) {
  const auto scores = cross_validate({separated(), separated()}, {{0, 1}}, {KnnEstimator::prop}, {});
  const double p = 0.995;
  EXPECT_NEAR(scores[0].lp, std::log(p * p / (p * p + (1 - p) * (1 - p))), 1e-12);
}

// Labels that do not depend on the feature: accuracy near chance.
TEST(CrossValidation, UninformativeFeatureScoresNearChance) {
  LabelledVectors s;
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) s.add({static_cast<double>(i)}, static_cast<int>(rng() >> 31));
  const auto scores = cross_validate({s}, {{0}}, {KnnEstimator::prop}, {});
  EXPECT_NEAR(scores[0].acc, 50.0, 12.0);
}

TEST(CrossValidation, RefusesMismatchedSpaces) {
  LabelledVectors other = separated();
  other.labels[0] = 1;
  EXPECT_THROW(cross_validate({separated(), other}, {{0, 1}}, {KnnEstimator::prop}, {}), std::invalid_argument);
  EXPECT_THROW(cross_validate({separated()}, {{1}}, {KnnEstimator::prop}, {}), std::invalid_argument);
  EXPECT_THROW(cross_validate({separated()}, {{}}, {KnnEstimator::prop}, {}), std::invalid_argument);
}
