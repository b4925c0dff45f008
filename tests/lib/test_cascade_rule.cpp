#include "classify/cascade_rule.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rice;

// tau = 4.95 mm, margin 0.5: shape decides in [4.45, 5.45].
TEST(CascadeRule, ShapeDecidesWithinTheMargin) {
  CascadeParams p;
  p.length.head_length_mm = 6.6;
  p.margin_mm = 0.5;
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 4.40, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 4.46, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 5.44, p));
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 5.50, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, std::nan(""), p));
  EXPECT_FALSE(needs_shape(ClassifyMethod::length, 4.95, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::shape, 9.0, p));
  p.margin_mm = 0.0;
  p.length.broken_threshold_mm = 5.0;
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 5.0, p));  // exactly at tau
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 5.01, p));
}

TEST(CascadeRule, BrokenWhenThePosteriorExceedsAHalf) {
  EXPECT_EQ(classify_by_posterior(0.51), GrainClass::broken);
  EXPECT_EQ(classify_by_posterior(0.5), GrainClass::head);
  EXPECT_EQ(classify_by_posterior(0.01), GrainClass::head);
  EXPECT_EQ(classify_by_posterior(std::nan("")), GrainClass::unknown);
}
