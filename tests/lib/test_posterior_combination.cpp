#include "knn/posterior_combination.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

// Eq. 2.37 by hand: (0.8 * 0.6, 0.2 * 0.4) / (0.48 + 0.08).
TEST(PosteriorCombination, NormalisedProduct) {
  const Posterior p = combine_posteriors({{0.8, 0.2}, {0.6, 0.4}});
  EXPECT_NEAR(p[0], 0.48 / 0.56, 1e-12);
  EXPECT_NEAR(p[1], 0.08 / 0.56, 1e-12);
  const Posterior one = combine_posteriors({{0.3, 0.7}});
  EXPECT_NEAR(one[1], 0.7, 1e-15);
}

TEST(PosteriorCombination, ManySmallFactorsDoNotUnderflow) {
  // Both products are 1e-1200 or smaller (0 in double); their ratio, 2^-400, is not.
  std::vector<Posterior> many(400, Posterior{1e-3, 2e-3});
  const Posterior p = combine_posteriors(many);
  EXPECT_NEAR(p[0] / p[1], std::pow(2.0, -400), 1e-9 * std::pow(2.0, -400));
  EXPECT_NEAR(p[1], 1.0, 1e-12);
}

TEST(PosteriorCombination, RefusesMismatchAndZeros) {
  EXPECT_THROW(combine_posteriors({}), std::invalid_argument);
  EXPECT_THROW(combine_posteriors({{0.5, 0.5}, {0.2, 0.3, 0.5}}), std::invalid_argument);
  EXPECT_THROW(combine_posteriors({{1.0, 0.0}}), std::invalid_argument);
}
