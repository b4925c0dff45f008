#include "knn/prop_estimator.h"

#include <gtest/gtest.h>

using namespace rice;

// Eq. 2.38 by hand: K = 3 neighbours, two of class 0 and one of class 2, C = 3.
TEST(PropEstimator, ProportionsWithModelFailure) {
  Neighbourhood nb;
  nb.nearest = {{0, 0, 1.0}, {1, 2, 2.0}, {2, 0, 3.0}};
  nb.votes = {2, 0, 1};
  const Posterior p = prop_posterior(nb, 0.01);
  EXPECT_NEAR(p[0], 0.99 * 2 / 3 + 0.01 / 3, 1e-15);
  EXPECT_NEAR(p[1], 0.01 / 3, 1e-15);
  EXPECT_NEAR(p[2], 0.99 / 3 + 0.01 / 3, 1e-15);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-15);
}
