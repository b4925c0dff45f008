#include "stats/sorted_window.h"

#include <algorithm>
#include <deque>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using rice::SortedWindow;

TEST(SortedWindow, HoldsTheAddedValuesAscending) {
  SortedWindow w;
  EXPECT_TRUE(w.sorted().empty());
  for (double v : {3.0, 1.0, 2.0}) w.add(v);
  EXPECT_EQ(w.sorted(), (std::vector<double>{1.0, 2.0, 3.0}));
  w.add(2.0);  // duplicates are kept, and one copy leaves per eviction
  w.evict(2.0);
  w.evict(3.0);
  EXPECT_EQ(w.sorted(), (std::vector<double>{1.0, 2.0}));
  w.clear();
  EXPECT_TRUE(w.sorted().empty());
}

// A sliding window of 50 over 2,000 random values, read at random moments:
// always the window's values, sorted (checked against sorting them afresh).
TEST(SortedWindow, FollowsASlidingWindowReadAtAnyMoment) {
  SortedWindow w;
  std::deque<double> window;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> value(0, 40);  // repeats on purpose
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int reads = 0;
  for (int i = 0; i < 2000; ++i) {
    const double v = value(rng) * 0.25;
    window.push_back(v);
    w.add(v);
    if (window.size() > 50) {
      w.evict(window.front());
      window.pop_front();
    }
    if (u(rng) < 0.1) {
      std::vector<double> expected(window.begin(), window.end());
      std::sort(expected.begin(), expected.end());
      ASSERT_EQ(w.sorted(), expected) << i;
      ++reads;
    }
  }
  EXPECT_GT(reads, 100);
}
