#include "knn/posterior.h"

#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(Posterior, ModelFailureShareKeepsEveryClassPossible) {
  const Posterior p = with_model_failure({1.0, 0.0, 0.0, 0.0}, 0.01);
  EXPECT_NEAR(p[0], 0.99 + 0.0025, 1e-15);
  EXPECT_NEAR(p[3], 0.0025, 1e-15);
  EXPECT_THROW(with_model_failure({0.5, 0.4}, 0.01), std::invalid_argument);  // sums to 0.9
  EXPECT_THROW(with_model_failure({1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(with_model_failure({}, 0.01), std::invalid_argument);
}

TEST(Posterior, DecisionBreaksTiesByTheGivenOrder) {
  EXPECT_EQ(posterior_decision({0.2, 0.5, 0.3}), 1);
  EXPECT_EQ(posterior_decision({0.4, 0.2, 0.4}), 0);
  EXPECT_EQ(posterior_decision({0.4, 0.2, 0.4}, {1, 2, 0}), 2);
}
