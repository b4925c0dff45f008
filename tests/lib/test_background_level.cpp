#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "health/background_level.h"

TEST(BackgroundLevel, IsTheBackgroundUnderAFewBrightKernels) {
  cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(14));
  // A fifth of the frame covered by kernels at 185: the median stays the background's.
  cv::rectangle(frame, cv::Rect(0, 0, 64, 240), cv::Scalar(185), cv::FILLED);
  EXPECT_DOUBLE_EQ(rice::background_level(frame), 14.0);
  EXPECT_DOUBLE_EQ(rice::background_level(frame, 1), 14.0);
}

TEST(BackgroundLevel, ReadsSixteenBitFramesAndRefusesOthers) {
  cv::Mat wide(100, 100, CV_16UC1, cv::Scalar(900));
  EXPECT_DOUBLE_EQ(rice::background_level(wide, 3), 900.0);
  EXPECT_THROW(rice::background_level(cv::Mat(10, 10, CV_32F)), std::invalid_argument);
  EXPECT_THROW(rice::background_level(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(rice::background_level(wide, 0), std::invalid_argument);
}
