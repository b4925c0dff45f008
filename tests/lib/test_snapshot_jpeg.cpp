// The snapshot is a JPEG a screen can show: decoded back, it has the frame's
// size and, within JPEG's loss, its brightness and colours.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "io/snapshot_jpeg.h"

using rice::ChannelOrder;
using rice::encode_snapshot_jpeg;

namespace {
cv::Mat decode(const std::vector<uint8_t>& jpeg) { return cv::imdecode(jpeg, cv::IMREAD_UNCHANGED); }
}  // namespace

TEST(SnapshotJpeg, AGreyFrameComesBackGreyAtItsSizeAndLevels) {
  cv::Mat grey(37, 61, CV_8UC1, cv::Scalar(40));
  grey(cv::Rect(0, 0, 30, 37)).setTo(200);
  const auto jpeg = encode_snapshot_jpeg(grey);
  ASSERT_GE(jpeg.size(), 4u);
  EXPECT_EQ(jpeg[0], 0xFF);  // JPEG start-of-image marker
  EXPECT_EQ(jpeg[1], 0xD8);
  const cv::Mat back = decode(jpeg);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(back.size(), grey.size());
  EXPECT_NEAR(back.at<uint8_t>(18, 10), 200, 6);
  EXPECT_NEAR(back.at<uint8_t>(18, 50), 40, 6);
}

TEST(SnapshotJpeg, ASixteenBitFrameIsScaledToItsBrightestPixel) {
  cv::Mat mono12(32, 32, CV_16UC1, cv::Scalar(1024));
  mono12(cv::Rect(0, 0, 16, 32)).setTo(4095);  // Mono12 full scale
  const cv::Mat back = decode(encode_snapshot_jpeg(mono12));
  EXPECT_NEAR(back.at<uint8_t>(16, 4), 255, 6);
  EXPECT_NEAR(back.at<uint8_t>(16, 28), 1024.0 * 255 / 4095, 6);  // 64
}

TEST(SnapshotJpeg, ColourOrderIsHonoured) {
  cv::Mat rgbx(16, 16, CV_8UC4, cv::Scalar(250, 10, 10, 0));  // red in RGBx order
  const cv::Mat back = decode(encode_snapshot_jpeg(rgbx, ChannelOrder::rgb));
  ASSERT_EQ(back.type(), CV_8UC3);
  const cv::Vec3b bgr = back.at<cv::Vec3b>(8, 8);
  EXPECT_GT(bgr[2], 200);  // red is the third channel of OpenCV's BGR
  EXPECT_LT(bgr[0], 60);
}

TEST(SnapshotJpeg, AnUnsupportedFrameIsRefused) {
  EXPECT_THROW(encode_snapshot_jpeg(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(encode_snapshot_jpeg(cv::Mat()), std::invalid_argument);
}
