#include "eval/singles_error_model.h"

#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(SinglesErrorModel, ObservedIsTheTrueShare) {
  // eq. 4.3: P B / ((100 - B) P + P B) = B / 100, whatever P.
  EXPECT_NEAR(observed_broken_pct(10.0, 95.0), 10.0, 1e-12);
  EXPECT_NEAR(observed_broken_pct(24.48, 60.0), 24.48, 1e-12);
}

TEST(SinglesErrorModel, Table42ByHand) {
  // B = 10, P = 95, delta = 1: 950 / (90 * 96 + 950) = 950 / 9590 = 9.9062 %.
  EXPECT_NEAR(adjusted_broken_pct(10.0, 95.0, 1.0), 100.0 * 950.0 / 9590.0, 1e-12);
  EXPECT_NEAR(singles_error_effect_pct(10.0, 95.0, 1.0), 100.0 * 950.0 / 9590.0 - 10.0, 1e-12);
  // delta = 10: 950 / (90 * 105 + 950) = 950 / 10400: -0.865, Table 4.2's -0.87.
  EXPECT_NEAR(singles_error_effect_pct(10.0, 95.0, 10.0), 100.0 * 950.0 / 10400.0 - 10.0, 1e-12);
  EXPECT_NEAR(singles_error_effect_pct(10.0, 95.0, 10.0), -0.87, 0.005);
}

TEST(SinglesErrorModel, RejectsOutOfRangeShares) {
  EXPECT_THROW(observed_broken_pct(-1.0, 95.0), std::invalid_argument);
  EXPECT_THROW(observed_broken_pct(10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(adjusted_broken_pct(10.0, 95.0, -95.0), std::invalid_argument);
}
