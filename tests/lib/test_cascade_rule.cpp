#include "classify/cascade_rule.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rice;

// tau = 4.95 mm, margin 0.5 on both sides (the thesis's symmetric cascade): shape decides in [4.45, 5.45].
TEST(CascadeRule, ShapeDecidesWithinTheMargin) {
  CascadeParams p;
  p.length.head_length_mm = 6.6;
  p.margin_mm = 0.5;
  p.margin_below_mm = 0.0;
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

// tau = 0.75 x 7.55 = 5.6625 mm (Basmati), 0.5 mm above and 2.0 mm below (the default): shape decides in
// [3.6625, 6.1625], which holds a whole Karacadag kernel of 4.45 mm.
TEST(CascadeRule, ShapeReachesFurtherBelowTauThanAbove) {
  CascadeParams p;
  EXPECT_DOUBLE_EQ(p.margin_mm, 0.5);
  EXPECT_DOUBLE_EQ(p.margin_below_mm, 2.0);
  p.length.head_length_mm = 7.55;
  EXPECT_NEAR(p.shape_from_mm(), 3.6625, 1e-12);
  EXPECT_NEAR(p.shape_to_mm(), 6.1625, 1e-12);
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 4.45, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 3.67, p));
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 3.65, p));
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 6.16, p));
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 6.17, p));
  // A margin below narrower than the margin: the margin on both sides.
  p.margin_below_mm = 0.2;
  EXPECT_NEAR(p.shape_from_mm(), 5.1625, 1e-12);
  EXPECT_TRUE(needs_shape(ClassifyMethod::cascade, 5.17, p));
  EXPECT_FALSE(needs_shape(ClassifyMethod::cascade, 5.15, p));
}

TEST(CascadeRule, BrokenWhenThePosteriorExceedsAHalf) {
  EXPECT_EQ(classify_by_posterior(0.51), GrainClass::broken);
  EXPECT_EQ(classify_by_posterior(0.5), GrainClass::head);
  EXPECT_EQ(classify_by_posterior(0.01), GrainClass::head);
  EXPECT_EQ(classify_by_posterior(std::nan("")), GrainClass::unknown);
}
