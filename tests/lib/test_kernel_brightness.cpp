#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "health/kernel_brightness.h"

TEST(KernelBrightness, IsTheMeanOfTheKernelsOwnPixels) {
  cv::Mat frame(100, 100, CV_8UC1, cv::Scalar(14));
  // 10 x 10 kernel: 50 pixels at 180 and 50 at 200 (mean 190) in a box twice as wide.
  frame(cv::Rect(40, 40, 5, 10)).setTo(180);
  frame(cv::Rect(45, 40, 5, 10)).setTo(200);
  EXPECT_DOUBLE_EQ(rice::kernel_brightness(frame, cv::Rect(35, 35, 20, 20), 100.0), 190.0);
  // A dimmer light scales it.
  cv::Mat dim;
  frame.convertTo(dim, CV_8U, 0.5);
  EXPECT_DOUBLE_EQ(rice::kernel_brightness(dim, cv::Rect(35, 35, 20, 20), 100.0), 95.0);
}

TEST(KernelBrightness, ClipsTheBoxAndBoundsTheArea) {
  cv::Mat frame(50, 50, CV_16UC1, cv::Scalar(1000));
  frame.at<uint16_t>(0, 0) = 3000;
  EXPECT_DOUBLE_EQ(rice::kernel_brightness(frame, cv::Rect(-5, -5, 10, 10), 1.0), 3000.0);
  EXPECT_DOUBLE_EQ(rice::kernel_brightness(frame, cv::Rect(-5, -5, 10, 10), 1e9), (3000.0 + 24 * 1000.0) / 25.0);
  EXPECT_TRUE(std::isnan(rice::kernel_brightness(frame, cv::Rect(60, 60, 5, 5), 10.0)));
  EXPECT_THROW(rice::kernel_brightness(cv::Mat(5, 5, CV_32F), cv::Rect(0, 0, 5, 5), 1.0), std::invalid_argument);
}
