#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "segment/edge_segment.h"
#include "core/math_constants.h"

namespace {

using rice::kPi;

// An anti-aliased bright disk (radius r, centre c) on a dark background:
// each pixel's coverage from 8x8 supersampling; truth = coverage >= 0.5.
void render_disk(cv::Size size, cv::Point2d c, double r, double bg, double fg, cv::Mat& gray, cv::Mat& truth) {
  gray.create(size, CV_8UC1);
  truth.create(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      int inside = 0;
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
          inside += std::hypot(x + (i + 0.5) / 8 - 0.5 - c.x, y + (j + 0.5) / 8 - 0.5 - c.y) <= r;
      const double cov = inside / 64.0;
      gray.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(bg + cov * (fg - bg));
      truth.at<uint8_t>(y, x) = cov >= 0.5 ? 255 : 0;
    }
  }
}

TEST(FillEnclosedBackground, FillsAClosedRingAndNotAnOpenOne) {
  cv::Mat ring = cv::Mat::zeros(40, 40, CV_8UC1);
  cv::circle(ring, cv::Point(20, 20), 10, cv::Scalar(255), 1, cv::LINE_8);
  cv::Mat filled = ring.clone();
  rice::fill_enclosed_background(filled);
  cv::Mat disk = cv::Mat::zeros(40, 40, CV_8UC1);
  cv::circle(disk, cv::Point(20, 20), 10, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  cv::Mat both;
  cv::bitwise_or(disk, ring, both);
  EXPECT_EQ(cv::countNonZero(filled != both), 0);
  // A two-pixel gap lets the outside in.
  cv::Mat open = ring.clone();
  open(cv::Rect(29, 19, 3, 3)).setTo(0);
  const int before = cv::countNonZero(open);
  rice::fill_enclosed_background(open);
  EXPECT_EQ(cv::countNonZero(open), before);
}

TEST(FillEnclosedBackground, RefusesBadInput) {
  cv::Mat empty;
  EXPECT_THROW(rice::fill_enclosed_background(empty), std::invalid_argument);
}

TEST(SegmentLog, RecoversAnAntiAliasedDiskToAPixelRing) {
  cv::Mat gray, truth;
  render_disk(cv::Size(80, 80), cv::Point2d(40.3, 39.6), 15.0, 14, 185, gray, truth);
  cv::Mat binary;
  rice::segment_log(gray, rice::EdgeParams{}, binary);
  // The band's outer edge sits at the zero crossing, the half-contrast line:
  // the area agrees with pi r^2 to within one perimeter pixel ring (2 pi r).
  EXPECT_NEAR(cv::countNonZero(binary), kPi * 15 * 15, 2 * kPi * 15 * 0.5);
  cv::Mat wrong;
  cv::bitwise_xor(binary, truth, wrong);
  EXPECT_LT(cv::countNonZero(wrong), 2 * kPi * 15 * 0.5);
}

TEST(SegmentCanny, ClosesAndFillsTheDiskOutline) {
  cv::Mat gray, truth;
  render_disk(cv::Size(80, 80), cv::Point2d(40.3, 39.6), 15.0, 14, 185, gray, truth);
  cv::Mat binary;
  rice::segment_canny(gray, rice::EdgeParams{}, binary);
  // Filled: the inside is foreground; Canny's edge pixels straddle the
  // boundary, so the area is within a ring of one pixel outside pi r^2.
  EXPECT_EQ(binary.at<uint8_t>(40, 40), 255);
  EXPECT_EQ(binary.at<uint8_t>(2, 2), 0);
  EXPECT_GT(cv::countNonZero(binary), kPi * 14 * 14);
  EXPECT_LT(cv::countNonZero(binary), kPi * 17 * 17);
}

TEST(EdgeSegment, AFlatFrameHasNoForeground) {
  cv::Mat binary;
  const cv::Mat flat(30, 30, CV_8UC1, cv::Scalar(14));
  rice::segment_log(flat, rice::EdgeParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
  rice::segment_canny(flat, rice::EdgeParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
}

TEST(EdgeSegment, RefusesBadParameters) {
  cv::Mat binary;
  rice::EdgeParams p;
  p.log_sigma = 0;
  EXPECT_THROW(rice::segment_log(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  p = rice::EdgeParams{};
  p.canny_low = 200;
  EXPECT_THROW(rice::segment_canny(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  EXPECT_THROW(rice::segment_canny(cv::Mat(8, 8, CV_16UC1), rice::EdgeParams{}, binary), std::invalid_argument);
}

}  // namespace
