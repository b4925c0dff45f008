#include "stats/median.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

using namespace rice;

TEST(Median, OddCountIsTheMiddleValue) { EXPECT_EQ(median_of({5.0, 1.0, 3.0}), 3.0); }

TEST(Median, EvenCountIsTheMeanOfTheTwoMiddleValues) { EXPECT_EQ(median_of({4.0, 1.0, 3.0, 2.0}), 2.5); }

TEST(Median, EmptyIsNotMeasured) { EXPECT_TRUE(std::isnan(median_of({}))); }

TEST(Median, GreyLevelsAreASampleLikeAnyOther) {
  EXPECT_EQ(median_of(std::vector<uint8_t>{200, 10, 30}), 30.0);
  EXPECT_EQ(median_of(std::vector<uint8_t>{255, 0, 10, 11}), 10.5);  // no uint8 wrap-around
}
