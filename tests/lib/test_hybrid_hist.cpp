#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "segment/hybrid_hist.h"

namespace {

rice::SmoothHybridHistParams two_by_one() {
  rice::SmoothHybridHistParams p;
  p.tiles_x = 2;
  p.tiles_y = 1;
  return p;
}

TEST(HybridHist, EachTileUsesItsOwnOtsuThreshold) {
  // Left tile: background 10, blob 100 -> Otsu 55. Right tile: background 60,
  // blob 200 -> Otsu 130. A pixel of 80 is foreground on the left only.
  cv::Mat gray(100, 200, CV_8UC1, cv::Scalar(10));
  gray(cv::Rect(100, 0, 100, 100)).setTo(60);
  gray(cv::Rect(20, 20, 30, 30)).setTo(100);
  gray(cv::Rect(120, 20, 30, 30)).setTo(200);
  gray.at<uint8_t>(80, 10) = 80;
  gray.at<uint8_t>(80, 110) = 80;
  cv::Mat binary;
  rice::segment_hybrid_hist(gray, two_by_one(), binary);
  EXPECT_EQ(binary.at<uint8_t>(30, 30), 255);
  EXPECT_EQ(binary.at<uint8_t>(30, 130), 255);
  EXPECT_EQ(binary.at<uint8_t>(80, 10), 255);  // 80 > 55
  EXPECT_EQ(binary.at<uint8_t>(80, 110), 0);   // 80 < 130
  EXPECT_EQ(binary.at<uint8_t>(5, 5), 0);
  EXPECT_EQ(binary.at<uint8_t>(5, 105), 0);  // 60 background of the right tile
}

TEST(HybridHist, AnEmptyTileIsForcedToBackgroundAsInTheThesis) {
  // A 60x20 blob in the left tile whose 20-pixel end pokes into the right
  // tile: the right tile has too few bright pixels for a peak (a spike of 20
  // makes smoothed bins of 20 / 3 < 0.002 * 5000), so it is forced to
  // background and the end is lost.
  cv::Mat gray(50, 200, CV_8UC1, cv::Scalar(10));
  gray(cv::Rect(40, 10, 60, 20)).setTo(180);
  gray(cv::Rect(100, 19, 10, 2)).setTo(180);  // the end: 20 px in the right tile
  cv::Mat binary;
  rice::segment_hybrid_hist(gray, two_by_one(), binary);
  EXPECT_EQ(cv::countNonZero(binary(cv::Rect(0, 0, 100, 50))), 60 * 20);
  EXPECT_EQ(cv::countNonZero(binary(cv::Rect(100, 0, 100, 50))), 0);
}

TEST(HybridHist, AFrameWithoutKernelsIsAllBackground) {
  cv::Mat gray(256, 256, CV_8UC1);
  cv::randn(gray, 14, 2);
  cv::Mat binary;
  rice::segment_hybrid_hist(gray, rice::SmoothHybridHistParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
}

TEST(HybridHist, RefusesBadInput) {
  cv::Mat binary;
  EXPECT_THROW(rice::segment_hybrid_hist(cv::Mat(), rice::SmoothHybridHistParams{}, binary), std::invalid_argument);
  rice::SmoothHybridHistParams p;
  p.tiles_x = 0;
  EXPECT_THROW(rice::segment_hybrid_hist(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
}

}  // namespace
