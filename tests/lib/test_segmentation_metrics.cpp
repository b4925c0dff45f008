#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "eval/segmentation_metrics.h"

namespace {

cv::Mat square(cv::Size size, cv::Rect r) {
  cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
  m(r).setTo(255);
  return m;
}

const cv::Size kSize(40, 40);
const cv::Rect kAll(0, 0, 40, 40);

TEST(ForegroundEdges, AreThePixelsWithABackground4Neighbour) {
  const cv::Mat edges = rice::foreground_edges(square(kSize, cv::Rect(10, 10, 10, 10)));
  EXPECT_EQ(cv::countNonZero(edges), 36);  // the 10x10 square's boundary: 100 - 64
  EXPECT_EQ(edges.at<uint8_t>(10, 10), 255);
  EXPECT_EQ(edges.at<uint8_t>(15, 15), 0);
  // Outside the image is background: a full frame's edge is its border.
  EXPECT_EQ(cv::countNonZero(rice::foreground_edges(cv::Mat(5, 5, CV_8UC1, cv::Scalar(255)))), 16);
}

TEST(MisclassificationError, IsTheShareOfPixelsInTheWrongClass) {
  const cv::Mat truth = square(kSize, cv::Rect(10, 10, 10, 10));
  EXPECT_DOUBLE_EQ(rice::misclassification_error(truth, truth, kAll), 0.0);
  // Shifted by one column: 10 pixels lost, 10 gained, of 1600.
  const cv::Mat shifted = square(kSize, cv::Rect(11, 10, 10, 10));
  EXPECT_DOUBLE_EQ(rice::misclassification_error(shifted, truth, kAll), 20.0 / 1600);
  // Over a 20x20 ROI the same 20 pixels are 5 %.
  EXPECT_DOUBLE_EQ(rice::misclassification_error(shifted, truth, cv::Rect(5, 5, 20, 20)), 20.0 / 400);
  EXPECT_DOUBLE_EQ(rice::misclassification_error(cv::Mat::zeros(kSize, CV_8UC1), truth, kAll), 100.0 / 1600);
}

TEST(EdgeMismatchError, IsTheShareOfTruthEdgesMissed) {
  const cv::Mat truth = square(kSize, cv::Rect(10, 10, 10, 10));
  EXPECT_DOUBLE_EQ(rice::edge_mismatch_error(truth, truth, kAll), 0.0);
  // One column to the right: of the truth's 36 edge pixels, the shifted
  // square's edges hold the top and bottom rows at x = 11..19 (2 x 9); its
  // side columns (x = 11, 20) miss the truth's (x = 10, 19): 18 of 36 matched.
  const cv::Mat shifted = square(kSize, cv::Rect(11, 10, 10, 10));
  EXPECT_DOUBLE_EQ(rice::edge_mismatch_error(shifted, truth, kAll), 1.0 - 18.0 / 36);
  EXPECT_DOUBLE_EQ(rice::edge_mismatch_error(cv::Mat::zeros(kSize, CV_8UC1), truth, kAll), 1.0);
}

TEST(ModifiedHausdorffDistance, OfAShiftIsTheShift) {
  const cv::Mat truth = square(kSize, cv::Rect(10, 10, 10, 10));
  EXPECT_DOUBLE_EQ(rice::modified_hausdorff_distance(truth, truth, kAll), 0.0);
  // Shifted by 3 columns: the side columns are 3 px from their nearest
  // match, the overlapping parts of the top and bottom rows 0, so the means
  // lie strictly between 0 and 3.
  const double d3 = rice::modified_hausdorff_distance(square(kSize, cv::Rect(13, 10, 10, 10)), truth, kAll);
  EXPECT_GT(d3, 0.0);
  EXPECT_LT(d3, 3.0);
  // A single-pixel object at distance 5 from a single-pixel truth: 5.
  cv::Mat a = cv::Mat::zeros(kSize, CV_8UC1), b = a.clone();
  a.at<uint8_t>(20, 20) = 255;
  b.at<uint8_t>(23, 24) = 255;
  EXPECT_NEAR(rice::modified_hausdorff_distance(a, b, kAll), 5.0, 1e-3);
  // Nothing found: capped at the ROI's diagonal.
  EXPECT_NEAR(rice::modified_hausdorff_distance(cv::Mat::zeros(kSize, CV_8UC1), truth, cv::Rect(0, 0, 31, 41 - 1)),
              std::hypot(30, 39), 1e-9);
}

TEST(ModifiedHausdorffDistance, IsTheLargerOfTheTwoMeans) {
  // a: one pixel at (20, 20). b: pixels at (20, 20) and (20, 30). d(a, b) = 0,
  // d(b, a) = (0 + 10) / 2 = 5: MHD = 5.
  cv::Mat a = cv::Mat::zeros(kSize, CV_8UC1), b = a.clone();
  a.at<uint8_t>(20, 20) = 255;
  b.at<uint8_t>(20, 20) = 255;
  b.at<uint8_t>(30, 20) = 255;
  EXPECT_NEAR(rice::modified_hausdorff_distance(a, b, kAll), 5.0, 1e-3);
  EXPECT_NEAR(rice::modified_hausdorff_distance(b, a, kAll), 5.0, 1e-3);
}

TEST(NormaliseByMaximum, DividesByTheLargest) {
  const auto n = rice::normalise_by_maximum({1.0, 4.0, 2.0});
  EXPECT_DOUBLE_EQ(n[0], 0.25);
  EXPECT_DOUBLE_EQ(n[1], 1.0);
  EXPECT_DOUBLE_EQ(n[2], 0.5);
  EXPECT_EQ(rice::normalise_by_maximum({0.0, 0.0}), (std::vector<double>{0.0, 0.0}));
  EXPECT_THROW(rice::normalise_by_maximum({1.0, -1.0}), std::invalid_argument);
}

TEST(ScoreSegmentation, RefusesMismatchedInput) {
  const cv::Mat a = cv::Mat::zeros(kSize, CV_8UC1);
  EXPECT_THROW(rice::score_segmentation(a, cv::Mat::zeros(10, 10, CV_8UC1), kAll), std::invalid_argument);
  EXPECT_THROW(rice::score_segmentation(a, a, cv::Rect(30, 30, 20, 20)), std::invalid_argument);
  EXPECT_THROW(rice::score_segmentation(a, a, cv::Rect()), std::invalid_argument);
  EXPECT_THROW(rice::score_segmentation(cv::Mat(), a, kAll), std::invalid_argument);
}

}  // namespace
