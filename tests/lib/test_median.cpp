#include "stats/median.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rice;

TEST(Median, OddCountIsTheMiddleValue) { EXPECT_EQ(median_of({5.0, 1.0, 3.0}), 3.0); }

TEST(Median, EvenCountIsTheMeanOfTheTwoMiddleValues) { EXPECT_EQ(median_of({4.0, 1.0, 3.0, 2.0}), 2.5); }

TEST(Median, EmptyIsNotMeasured) { EXPECT_TRUE(std::isnan(median_of({}))); }
