#include "shape/curvature_histogram.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

// Square of side 2 resampled at 20 points 0.4 mm apart from a corner: the four
// corners turn by +pi/2, the 16 other points by 0. Five bins of pi/5 over
// [-pi/2, pi/2]: 0 falls in bin 2, pi/2 on the upper edge goes to bin 4.
TEST(CurvatureHistogram, SquareByHand) {
  CurvatureHistogramParams p;
  p.bins = 5;
  p.samples_per_bin = 4;
  const auto h = curvature_histogram({{1, -1}, {1, 1}, {-1, 1}, {-1, -1}}, p);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(h[0], 0.0, 1e-12);
  EXPECT_NEAR(h[1], 0.0, 1e-12);
  EXPECT_NEAR(h[2], 16.0 / 20, 1e-12);
  EXPECT_NEAR(h[3], 0.0, 1e-12);
  EXPECT_NEAR(h[4], 4.0 / 20, 1e-12);
}

// A circle turns by 2 pi / 64 at each of its 64 samples: all in bin 8 of 16
// (width pi/16, bin 8 covers [0, pi/16)).
TEST(CurvatureHistogram, CircleTurnsEvenly) {
  std::vector<cv::Point2d> c;
  for (int i = 0; i < 1000; ++i) c.emplace_back(3 * std::cos(2 * M_PI * i / 1000), 3 * std::sin(2 * M_PI * i / 1000));
  const auto h = curvature_histogram(c);
  ASSERT_EQ(h.size(), 16u);
  EXPECT_NEAR(h[8], 1.0, 1e-12);
}

// A sharp corner (a broken end) puts mass in the high-turn bins that a
// smooth outline of the same size leaves empty.
TEST(CurvatureHistogram, SharpCornersReachHighBins) {
  std::vector<cv::Point2d> rounded, cut;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    rounded.emplace_back(3 * std::cos(t), 1.5 * std::sin(t));
    if (std::cos(t) < 0.5) cut.emplace_back(3 * std::cos(t), 1.5 * std::sin(t));  // ellipse cut at x = 1.5
  }
  const auto hr = curvature_histogram(rounded), hc = curvature_histogram(cut);
  double high_r = 0, high_c = 0;
  // Bins 11-15 hold turns above 3 pi / 16 = 0.59 rad. The smooth ends turn by
  // about 0.3 rad per sample; each cut corner turns by about 1.29 rad, split
  // over at most two samples, so at least one of them exceeds 0.64 rad.
  for (int b = 11; b < 16; ++b) high_r += hr[b], high_c += hc[b];
  EXPECT_EQ(high_r, 0.0);
  EXPECT_GE(high_c, 2.0 / 64);
}

TEST(CurvatureHistogram, RefusesBadParameters) {
  const std::vector<cv::Point2d> sq = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  CurvatureHistogramParams p;
  p.bins = 0;
  EXPECT_THROW(curvature_histogram(sq, p), std::invalid_argument);
  p = {};
  p.max_turn_rad = 4.0;
  EXPECT_THROW(curvature_histogram(sq, p), std::invalid_argument);
}
