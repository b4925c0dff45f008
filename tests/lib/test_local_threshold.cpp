#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "segment/local_threshold.h"

namespace {

using rice::LocalThresholdParams;

TEST(LocalMeanAndDeviation, MatchBruteForceWithTheWindowClippedAtTheBorder) {
  cv::Mat gray(13, 17, CV_8UC1);
  cv::randu(gray, 0, 256);
  cv::Mat mean, deviation;
  rice::local_mean_and_deviation(gray, 5, mean, deviation);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      double s = 0, q = 0;
      int n = 0;
      for (int v = std::max(0, y - 2); v <= std::min(gray.rows - 1, y + 2); ++v) {
        for (int u = std::max(0, x - 2); u <= std::min(gray.cols - 1, x + 2); ++u) {
          const double g = gray.at<uint8_t>(v, u);
          s += g;
          q += g * g;
          ++n;
        }
      }
      const double mu = s / n;
      ASSERT_NEAR(mean.at<float>(y, x), mu, 1e-3) << x << "," << y;
      ASSERT_NEAR(deviation.at<float>(y, x), std::sqrt(std::max(0.0, q / n - mu * mu)), 1e-2) << x << "," << y;
    }
  }
}

TEST(Niblack, ForegroundIsAboveTheMeanPlusPointTwoSigma) {
  // A window holding 0 (x n0) and 100 (x n1): with k = -0.2 the rule on the
  // negative is g > mu + 0.2 sigma. 1x3 frame, a window covering all of it:
  // levels 0, 100, 100 -> mu 66.7, sigma 47.1, t = 76.1.
  const cv::Mat gray = (cv::Mat_<uint8_t>(1, 3) << 0, 100, 100);
  LocalThresholdParams p;
  p.window_px = 5;  // every window covers the whole frame
  cv::Mat binary;
  rice::segment_niblack(gray, p, binary);
  EXPECT_EQ(binary.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(binary.at<uint8_t>(0, 1), 255);
  EXPECT_EQ(binary.at<uint8_t>(0, 2), 255);
  // A fourth pixel at 80: mu 70, sigma 41.2, t = 78.2, foreground; at 75:
  // mu 68.75, sigma 41.0, t = 76.9, background (a 7 px window covers all four).
  p.window_px = 7;
  rice::segment_niblack((cv::Mat_<uint8_t>(1, 4) << 0, 100, 100, 80), p, binary);
  EXPECT_EQ(binary.at<uint8_t>(0, 3), 255);
  rice::segment_niblack((cv::Mat_<uint8_t>(1, 4) << 0, 100, 100, 75), p, binary);
  EXPECT_EQ(binary.at<uint8_t>(0, 3), 0);
}

TEST(Niblack, AFlatFrameHasNoForeground) {
  cv::Mat binary;
  rice::segment_niblack(cv::Mat(40, 40, CV_8UC1, cv::Scalar(14)), LocalThresholdParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
}

TEST(Sauvola, FindsABrightDiskAndLeavesANoisyBackground) {
  cv::Mat gray(200, 200, CV_8UC1);
  cv::randn(gray, 14, 2);
  cv::circle(gray, cv::Point(100, 100), 12, cv::Scalar(185), cv::FILLED);
  cv::Mat disk = cv::Mat::zeros(gray.size(), CV_8UC1);
  cv::circle(disk, cv::Point(100, 100), 12, cv::Scalar(255), cv::FILLED);
  cv::Mat binary;
  rice::segment_sauvola(gray, LocalThresholdParams{}, binary);
  // Background windows: the negative's threshold is about (255 - 14) / 2, far
  // below the negative background of 241, so no background pixel passes.
  cv::Mat wrong;
  cv::bitwise_xor(binary, disk, wrong);
  EXPECT_EQ(cv::countNonZero(wrong), 0);
}

TEST(LocalThreshold, RefusesBadParameters) {
  cv::Mat binary;
  LocalThresholdParams p;
  p.window_px = 4;
  EXPECT_THROW(rice::segment_niblack(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  p = LocalThresholdParams{};
  p.sauvola_range = 0;
  EXPECT_THROW(rice::segment_sauvola(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  p = LocalThresholdParams{};
  p.niblack_k = NAN;
  EXPECT_THROW(rice::segment_niblack(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  EXPECT_THROW(rice::segment_niblack(cv::Mat(), LocalThresholdParams{}, binary), std::invalid_argument);
}

}  // namespace
