#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "segment/post_filters.h"
#include "segment/segmenter.h"
#include "sim/chute_sim.h"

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

// ---- 16-bit frames (grey_binning.h, docs/segmentation.md "16-bit frames") ----

// An 8-bit frame as a Mono-N camera in a 16-bit container gives it:
// p = round(v * (2^N - 1) / 255), as rice-fake-camera scales.
cv::Mat scaled_to_bits(const cv::Mat& gray8, int bits) {
  cv::Mat out;
  gray8.convertTo(out, CV_16U, ((1 << bits) - 1) / 255.0);
  return out;
}

// Objects the post filters keep as candidates (dust, under 100 px, is dropped).
size_t object_count(const cv::Mat& binary) {
  size_t n = 0;
  for (const auto& o : rice::extract_objects(binary, rice::PostFilterParams{}))
    n += o.flag != rice::SegmentFlag::dust;
  return n;
}

// Tolerance: the same number of objects larger than dust and IoU > 0.99 with
// the 8-bit binary. (Exactly equal is not promised: a scaled frame's bins are
// the 8-bit levels minus the frame's minimum, which the smoothed thresholds and
// Sauvola's negative see in float; localvar and localvarratio run on the
// unrounded 16-bit levels, which carry the scaling's rounding, a few
// hundredths of a level.)
TEST_P(EveryMethod, SixteenBitSimulatorFramesSegmentLikeTheEightBitFrame) {
  rice::sim::SimParams sp;
  sp.width = 680;
  sp.height = 512;
  sp.coverage = 0.05;
  rice::sim::ChuteSimulator sim(sp, 41);
  SegmentParams p;
  p.method = GetParam();
  for (int f = 0; f < 2; ++f) {
    const cv::Mat gray8 = sim.next_frame().image;
    cv::Mat binary8;
    rice::segment_frame(gray8, p, binary8);
    ASSERT_GT(object_count(binary8), 5u);
    for (int bits : {12, 16}) {
      cv::Mat binary16;
      rice::segment_frame(scaled_to_bits(gray8, bits), p, binary16);
      ASSERT_EQ(binary16.type(), CV_8UC1);
      EXPECT_EQ(object_count(binary16), object_count(binary8)) << rice::to_string(p.method) << " Mono" << bits;
      EXPECT_GT(intersection_over_union(binary16, binary8), 0.99) << rice::to_string(p.method) << " Mono" << bits;
    }
  }
}

TEST_P(EveryMethod, SixteenBitFramesWithoutKernelGiveNoForeground) {
  cv::Mat noise8(480, 640, CV_8UC1);
  cv::randn(noise8, 14, 2);
  // Sensor noise of a Mono12 camera at the 16-bit resolution: sd 32 counts on
  // 224 (the 8-bit frame's 2 on 14), drawn in 16 bits, not scaled.
  cv::Mat noise16(480, 640, CV_16UC1);
  cv::randn(noise16, 224, 32);
  const cv::Mat frames[] = {scaled_to_bits(noise8, 12), noise16, scaled_to_bits(noise8, 16),
                            cv::Mat(480, 640, CV_16UC1, cv::Scalar(224)), cv::Mat(480, 640, CV_16UC1, cv::Scalar(4095)),
                            cv::Mat(480, 640, CV_16UC1, cv::Scalar(65535))};
  const char* names[] = {"Mono12 noise", "16-bit noise", "Mono16 noise", "constant", "Mono12 saturated",
                         "Mono16 saturated"};
  SegmentParams p;
  p.method = GetParam();
  for (int i = 0; i < 6; ++i) {
    cv::Mat binary;
    rice::segment_frame(frames[i], p, binary);
    EXPECT_EQ(cv::countNonZero(binary), 0) << rice::to_string(p.method) << " on the " << names[i] << " frame";
  }
}

// Content a top-byte conversion would lose: kernels 100 counts above the
// background, under 256 counts (levels 50 and 150) and high in the Mono16
// range (30000 and 30100), with 16-bit sensor noise of 3 counts.
// Sauvola's rule is not shift-invariant and wants contrast against R = 128
// (local_threshold.h): it misses 100-level kernels in an 8-bit frame as well.
// For it the test is that content at 30000 counts is treated as at 50.
TEST_P(EveryMethod, LowContrastSixteenBitKernelsAreFound) {
  cv::Mat at_50;
  cv::theRNG().state = 20261213;
  cv::Mat noise(480, 640, CV_32F);
  cv::randn(noise, 0, 3);  // the same noise at both levels
  for (int background : {50, 30000}) {
    cv::Mat gray8, truth;
    kernel_frame(gray8, truth, 0.0);  // 185 on 14
    cv::Mat gray16;
    cv::Mat is_kernel = gray8 > 100;
    gray16 = cv::Mat(gray8.size(), CV_16UC1, cv::Scalar(background));
    gray16.setTo(background + 100, is_kernel);
    cv::Mat real;
    gray16.convertTo(real, CV_32F);
    real += noise;
    real.convertTo(gray16, CV_16U);
    SegmentParams p;
    p.method = GetParam();
    cv::Mat binary;
    rice::segment_frame(gray16, p, binary);
    // The same bounds as on the 8-bit clean frame (FindsSharpKernelsOnACleanBackground),
    // Niblack's noise foreground aside (40 % of a flat noisy background, local_threshold.h).
    const double min_iou = p.method == SegmentMethod::canny ? 0.75 : 0.95;
    if (p.method == SegmentMethod::localvarratio) {
      if (background == 50) {
        at_50 = binary.clone();
      } else {
        EXPECT_LE(cv::countNonZero(binary != at_50), 0.01 * cv::countNonZero(truth));
      }
    } else if (p.method == SegmentMethod::localvar || p.method == SegmentMethod::log) {
      // Both mark noise at this contrast (3 counts of noise on a 100-count
      // step: SNR 33, as 6 on 200 in 8 bits), as they do on 8-bit frames; the
      // kernels must be found.
      EXPECT_GT(cv::countNonZero(binary & truth), 0.95 * cv::countNonZero(truth)) << "background " << background;
    } else {
      EXPECT_GT(intersection_over_union(binary, truth), min_iou)
          << rice::to_string(p.method) << " background " << background;
    }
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
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_16SC1), SegmentParams{}, binary), std::invalid_argument);
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_32FC1), SegmentParams{}, binary), std::invalid_argument);
  SegmentParams p;
  p.method = static_cast<SegmentMethod>(42);
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
  p = SegmentParams{};
  p.local.window_px = 0;
  EXPECT_THROW(rice::segment_frame(cv::Mat(8, 8, CV_8UC1), p, binary), std::invalid_argument);
}

}  // namespace

TEST(Segmenter, EveryMethodHasAThesisNameAndASummary) {
  for (const SegmentMethod m : rice::all_segment_methods()) {
    EXPECT_FALSE(std::string(rice::thesis_name(m)).empty()) << rice::to_string(m);
    EXPECT_GT(std::string(rice::summary(m)).size(), 5u) << rice::to_string(m);
  }
  EXPECT_EQ(std::string(rice::summary(SegmentMethod::globalhist)), "Otsu's global threshold");
}
