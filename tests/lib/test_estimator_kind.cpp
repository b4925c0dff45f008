#include "knn/estimator_kind.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

using namespace rice;

TEST(EstimatorKind, TenEstimatorsWithTheThesisNames) {
  ASSERT_EQ(all_knn_estimators().size(), 10u);
  for (KnnEstimator e : all_knn_estimators()) {
    EXPECT_EQ(knn_estimator_from_string(to_string(e)), e);
    EXPECT_EQ(knn_estimator_from_string(nick(e)), e);
  }
  EXPECT_STREQ(to_string(KnnEstimator::confmat_rank_votingsplit), "CONFMAT+RANK+VOTINGSPLIT");
  EXPECT_EQ(knn_estimator_from_string("Rank+VotingSplit"), KnnEstimator::rank_votingsplit);
  EXPECT_THROW(knn_estimator_from_string("parzen"), std::invalid_argument);
}

TEST(EstimatorKind, EveryEstimatorHasASummary) {
  for (const KnnEstimator e : all_knn_estimators()) EXPECT_NE(std::string(summary(e)), "?") << to_string(e);
  EXPECT_NE(std::string(summary(KnnEstimator::prop)).find("eq. 2.38"), std::string::npos);
}
