#include "classify/length_rule.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rice;

TEST(LengthRule, TauIsThreeQuartersOfHeadLengthByDefault) {
  LengthRuleParams p;
  p.head_length_mm = 6.6;
  EXPECT_NEAR(p.threshold_mm(), 4.95, 1e-12);
  EXPECT_EQ(classify_by_length(4.94, p), GrainClass::broken);
  EXPECT_EQ(classify_by_length(4.95, p), GrainClass::head);  // broken is strictly shorter than tau
}

TEST(LengthRule, ExplicitThresholdOverrides) {
  LengthRuleParams p;
  p.broken_threshold_mm = 5.5;
  EXPECT_EQ(classify_by_length(5.4, p), GrainClass::broken);
  EXPECT_EQ(classify_by_length(5.6, p), GrainClass::head);
}

TEST(LengthRule, UnmeasuredIsUnknown) {
  EXPECT_EQ(classify_by_length(std::nan(""), LengthRuleParams{}), GrainClass::unknown);
}
