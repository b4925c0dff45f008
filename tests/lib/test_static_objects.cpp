#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "health/static_objects.h"

using rice::StaticObjectDetector;
using rice::StaticObjectParams;

TEST(StaticObjects, FindsAnObjectThatStaysAndForgetsItWhenItGoes) {
  StaticObjectParams p;  // 8 px cells, window 40 frames, presence 0.5
  StaticObjectDetector d(p);
  const cv::Size size(320, 240);
  std::mt19937_64 rng(5);
  // The flow keeps to the right half, away from the object's neighbourhood, so its presence is the object's alone.
  std::uniform_real_distribution<double> x(200, 320), y(0, 240), jitter(-0.3, 0.3);
  // Presence after n frames with it: 1 - (1 - 1/40)^n, at least 0.5 from n = 28 on.
  int found_at = -1;
  for (int n = 1; n <= 60; ++n) {
    std::vector<cv::Point2d> c = {{100.0 + jitter(rng), 60.0 + jitter(rng)}};
    for (int k = 0; k < 5; ++k) c.emplace_back(x(rng), y(rng));  // the flow
    d.update(size, c);
    if (found_at < 0 && !d.static_positions().empty()) found_at = n;
  }
  EXPECT_EQ(found_at, 28);
  const std::vector<cv::Point2d> at = d.static_positions();
  ASSERT_EQ(at.size(), 1u);
  EXPECT_NEAR(at[0].x, 100.0, 0.5);
  EXPECT_NEAR(at[0].y, 60.0, 0.5);
  // Gone: presence ~(1 - (1-1/40)^60) (1 - 1/40)^m falls under 0.5 after m = 21 frames.
  int lost_after = -1;
  for (int m = 1; m <= 60 && lost_after < 0; ++m) {
    d.update(size, {{x(rng), y(rng)}});
    if (d.static_positions().empty()) lost_after = m;
  }
  EXPECT_GE(lost_after, 18);
  EXPECT_LE(lost_after, 24);
}

TEST(StaticObjects, AFlowAloneHasNone) {
  StaticObjectDetector d;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(0, 320), y(0, 240);
  for (int n = 0; n < 3000; ++n) {
    std::vector<cv::Point2d> c;
    for (int k = 0; k < 10; ++k) c.emplace_back(x(rng), y(rng));
    d.update(cv::Size(320, 240), c);
    ASSERT_TRUE(d.static_positions().empty()) << "frame " << n;
  }
}

TEST(StaticObjects, RefusesBadParams) {
  EXPECT_THROW(StaticObjectDetector(StaticObjectParams{0, 40.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(StaticObjectDetector(StaticObjectParams{8, 0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(StaticObjectDetector(StaticObjectParams{8, 40.0, 1.5}), std::invalid_argument);
}
