#include <gtest/gtest.h>

#include <cmath>

#include "health/drift_tracker.h"

using rice::DriftParams;
using rice::DriftTracker;

TEST(DriftTracker, NoReferenceUntilEnoughSamples) {
  DriftTracker t(DriftParams{10.0, 5});
  EXPECT_TRUE(std::isnan(t.value()));
  for (int i = 0; i < 4; ++i) t.add(100.0);
  EXPECT_FALSE(t.has_reference());
  EXPECT_TRUE(std::isnan(t.ratio()));
  t.add(100.0);
  EXPECT_DOUBLE_EQ(t.reference(), 100.0);
  EXPECT_DOUBLE_EQ(t.ratio(), 1.0);
}

TEST(DriftTracker, StepFollowsTheExponentialWithTheWindow) {
  // Reference: the mean of the first 20 samples (10 and 30: 20). After the
  // window is full, each sample moves the value by 1/W of the way, so k
  // samples of 50 after a settled 20 leave 50 - 30 (1 - 1/W)^k.
  DriftTracker t(DriftParams{20.0, 20});
  for (int i = 0; i < 20; ++i) t.add(i % 2 ? 30.0 : 10.0);
  EXPECT_DOUBLE_EQ(t.reference(), 20.0);
  for (int i = 0; i < 2000; ++i) t.add(20.0);
  for (int k = 0; k < 15; ++k) t.add(50.0);
  EXPECT_NEAR(t.value(), 50.0 - 30.0 * std::pow(1.0 - 1.0 / 20.0, 15), 1e-9);
  EXPECT_NEAR(t.drift(), t.value() - 20.0, 1e-12);
}

TEST(DriftTracker, IgnoresNonFiniteSamplesAndRefusesBadParams) {
  DriftTracker t(DriftParams{5.0, 1});
  t.add(NAN);
  t.add(INFINITY);
  EXPECT_EQ(t.samples(), 0u);
  t.add(3.0);
  EXPECT_DOUBLE_EQ(t.value(), 3.0);
  EXPECT_THROW(DriftTracker(DriftParams{0.5, 1}), std::invalid_argument);
  EXPECT_THROW(DriftTracker(DriftParams{5.0, 0}), std::invalid_argument);
}
