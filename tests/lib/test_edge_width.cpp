#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "health/edge_width.h"

namespace {

// A bright disc of radius 30 px, anti-aliased by 8x supersampling, on a dark
// background, and its 8-connected outer contour.
cv::Mat disc_frame() {
  cv::Mat fine(960, 960, CV_8UC1, cv::Scalar(0));
  cv::circle(fine, cv::Point(480, 480), 240, cv::Scalar(255), cv::FILLED);
  cv::Mat coarse;
  cv::resize(fine, coarse, cv::Size(120, 120), 0, 0, cv::INTER_AREA);
  cv::Mat frame;
  coarse.convertTo(frame, CV_8U, (180.0 - 14.0) / 255.0, 14.0);
  return frame;
}

std::vector<cv::Point> contour_of(const cv::Mat& frame) {
  cv::Mat mask = frame > 97;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  return contours.at(0);
}

}  // namespace

TEST(EdgeWidth, ASharpEdgeIsAboutAPixelWide) {
  const cv::Mat frame = disc_frame();
  // Area sampling makes the edge a linear ramp one pixel long: 10-90 % is 0.8 px
  // (bilinear sampling between pixel centres widens it a little).
  const double w = rice::edge_width_px(frame, contour_of(frame));
  EXPECT_GT(w, 0.6);
  EXPECT_LT(w, 1.3);
}

TEST(EdgeWidth, AGaussianBlurWidensItTo2Point56Sigma) {
  const cv::Mat sharp = disc_frame();
  const std::vector<cv::Point> contour = contour_of(sharp);
  for (double sigma : {1.0, 1.5}) {
    cv::Mat blurred;
    cv::GaussianBlur(sharp, blurred, cv::Size(0, 0), sigma);
    // A step blurred by a Gaussian falls from 90 % to 10 % over 2 * 1.2816 sigma;
    // the one-pixel ramp adds in quadrature about (0.8 px)^2.
    const double expected = std::hypot(2.563 * sigma, 0.8);
    EXPECT_NEAR(rice::edge_width_px(blurred, contour), expected, 0.12 * expected) << "sigma " << sigma;
  }
}

TEST(EdgeWidth, NaNWithoutContrastAndErrorsForBadInput) {
  cv::Mat flat(120, 120, CV_8UC1, cv::Scalar(50));
  const std::vector<cv::Point> contour = contour_of(disc_frame());
  EXPECT_TRUE(std::isnan(rice::edge_width_px(flat, contour)));
  EXPECT_THROW(rice::edge_width_px(cv::Mat(10, 10, CV_32F), contour), std::invalid_argument);
  rice::EdgeWidthParams bad;
  bad.sample_step_px = 0.0;
  EXPECT_THROW(rice::edge_width_px(flat, contour, bad), std::invalid_argument);
}
