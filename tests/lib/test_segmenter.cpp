#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "segment/segmenter.h"

namespace {

using rice::SegmentMethod;
using rice::SegmentParams;

// Three kernel-like ellipses (bright 185 on 14, sensor noise sd 2) and their mask.
void kernel_frame(cv::Mat& gray, cv::Mat& truth, double noise_sd) {
  gray.create(480, 640, CV_8UC1);
  gray.setTo(14);
  truth = cv::Mat::zeros(gray.size(), CV_8UC1);
  const cv::RotatedRect kernels[] = {{{150, 120}, {80, 24}, 20}, {{400, 300}, {80, 24}, 100}, {{520, 90}, {50, 22}, 0}};
  for (const cv::RotatedRect& k : kernels) {
    cv::ellipse(gray, k, cv::Scalar(185), cv::FILLED, cv::LINE_8);
    cv::ellipse(truth, k, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  }
  if (noise_sd > 0) {
    cv::Mat noise(gray.size(), CV_16SC1);
    cv::randn(noise, 0, noise_sd);
    cv::Mat sum;
    gray.convertTo(sum, CV_16SC1);
    sum += noise;
    sum.convertTo(gray, CV_8UC1);
  }
}

double intersection_over_union(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / cv::countNonZero(a | b);
}

class EveryMethod : public ::testing::TestWithParam<SegmentMethod> {};

TEST_P(EveryMethod, FindsSharpKernelsOnACleanBackground) {
  cv::Mat gray, truth, binary;
  kernel_frame(gray, truth, 0.0);
  SegmentParams p;
  p.method = GetParam();
  rice::segment_frame(gray, p, binary);
  ASSERT_EQ(binary.size(), gray.size());
  ASSERT_EQ(binary.type(), CV_8UC1);
  // Canny's filled edges and LoG's band reach up to a pixel outside the edge:
  // for 80x24 ellipses a one-pixel ring is about 17 % of the area.
  const double min_iou = (p.method == SegmentMethod::canny || p.method == SegmentMethod::log) ? 0.75 : 0.97;
  EXPECT_GT(intersection_over_union(binary, truth), min_iou) << rice::to_string(p.method);
}

TEST_P(EveryMethod, NoKernelNoForeground) {
  // The empty-frame guarantee: sensor noise on a dark plate, a constant frame,
  // a saturated frame, a dusty plate.
  cv::Mat noisy(480, 640, CV_8UC1);
  cv::randn(noisy, 14, 2);
  // The dusty plate at the thesis's frame size (8x8 tiles of 170x128): a
  // texture correlated over 2 px has only about 100 independent samples in a
  // 80x60 tile, whose histogram can then be genuinely lumpy.
  cv::Mat dusty(1024, 1360, CV_32F);
  cv::randn(dusty, 0, 1);
  cv::GaussianBlur(dusty, dusty, cv::Size(0, 0), 2.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(dusty, mean, sd);
  dusty.convertTo(dusty, CV_8UC1, 7.0 / sd[0], 24.0 - 7.0 * mean[0] / sd[0]);
  const cv::Mat frames[] = {noisy, cv::Mat(480, 640, CV_8UC1, cv::Scalar(14)),
                            cv::Mat(480, 640, CV_8UC1, cv::Scalar(255)), dusty};
  SegmentParams p;
  p.method = GetParam();
  const char* names[] = {"noise", "constant", "saturated", "dusty"};
  for (int i = 0; i < 4; ++i) {
    cv::Mat binary;
    rice::segment_frame(frames[i], p, binary);
    EXPECT_EQ(cv::countNonZero(binary), 0) << rice::to_string(p.method) << " on the " << names[i] << " frame";
  }
}

INSTANTIATE_TEST_SUITE_P(Segmenter, EveryMethod, ::testing::ValuesIn(rice::all_segment_methods()),
                         [](const ::testing::TestParamInfo<SegmentMethod>& info) {
                           return std::string(rice::to_string(info.param));
                         });

TEST(Segmenter, NamesRoundTrip) {
  EXPECT_EQ(rice::all_segment_methods().size(), 9u);
  for (SegmentMethod m : rice::all_segment_methods()) EXPECT_EQ(rice::parse_segment_method(rice::to_string(m)), m);
  EXPECT_STREQ(rice::thesis_name(SegmentMethod::log), "EDGELOG");
  EXPECT_STREQ(rice::thesis_name(SegmentMethod::smoothhybridhist), "SMOOTHHYBRIDHIST");
  try {
    rice::parse_segment_method("otsu");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("globalhist"), std::string::npos) << e.what();
  }
}

TEST(Segmenter, DefaultIsSmoothHybridHist) { EXPECT_EQ(SegmentParams{}.method, SegmentMethod::smoothhybridhist); }

TEST(Segmenter, GlobalMethodsOnNoisyKernelsFollowTheirThresholds) {
  // With noise the global methods still split the two levels cleanly.
  cv::Mat gray, truth, binary;
  kernel_frame(gray, truth, 2.0);
  for (SegmentMethod m : {SegmentMethod::naive, SegmentMethod::globalhist, SegmentMethod::minerror}) {
    SegmentParams p;
    p.method = m;
    rice::segment_frame(gray, p, binary);
    EXPECT_GT(intersection_over_union(binary, truth), 0.97) << rice::to_string(m);
  }
}

TEST(Segmenter, RefusesBadInput) {
  cv::Mat binary;
  EXPECT_THROW(rice::segment_frame(cv::Mat(), SegmentParams{}, binary), std::invalid_argument);
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_8UC3), SegmentParams{}, binary), std::invalid_argument);
  SegmentParams p;
  p.method = static_cast<SegmentMethod>(42);
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  p = SegmentParams{};
  p.local.window_px = 0;
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
}

}  // namespace
