// Fuzz-style robustness of contour extraction, built with AddressSanitizer
// and UBSan from the lib/segment sources (tests/meson.build): thousands of
// random frames (sizes down to 1x1, random content, constant, saturated,
// strided views; 8-bit and 16-bit) through every method and the post filters. Any
// out-of-bounds access or undefined behaviour aborts the test.
#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <random>

#include "segment/post_filters.h"
#include "eval/segmentation_metrics.h"
#include "segment/segmenter.h"

namespace {

cv::Mat random_frame(std::mt19937_64& rng, int width, int height, int kind) {
  cv::Mat frame(height, width, CV_8UC1);
  switch (kind) {
    case 0:
      cv::randu(frame, 0, 256);
      break;  // uniform noise
    case 1:
      frame.setTo(static_cast<int>(rng() % 256));
      break;  // constant
    case 2:
      frame.setTo(255);
      break;  // saturated
    case 3:
      frame.setTo(0);
      break;   // black
    case 4: {  // kernels on noise
      cv::randn(frame, 14, 2);
      const int n = 1 + static_cast<int>(rng() % 6);
      for (int i = 0; i < n; ++i) {
        const cv::Point c(static_cast<int>(rng() % width), static_cast<int>(rng() % height));
        const cv::Size axes(1 + static_cast<int>(rng() % 40), 1 + static_cast<int>(rng() % 12));
        cv::ellipse(frame, c, axes, static_cast<double>(rng() % 180), 0, 360, cv::Scalar(150 + rng() % 106),
                    cv::FILLED);
      }
      break;
    }
    default: {  // two levels, random pattern
      cv::Mat mask(height, width, CV_8UC1);
      cv::randu(mask, 0, 2);
      frame = mask * 200 + 10;
      break;
    }
  }
  return frame;
}

rice::SegmentParams random_params(std::mt19937_64& rng, rice::SegmentMethod method) {
  rice::SegmentParams p;
  p.method = method;
  if (rng() % 2) {
    p.tiles.tiles_x = 1 + static_cast<int>(rng() % 16);
    p.tiles.tiles_y = 1 + static_cast<int>(rng() % 16);
    p.tiles.peak_eta = (rng() % 100) / 1000.0;
    p.tiles.smooth_kernel = 1 + 2 * static_cast<int>(rng() % 5);
    p.local.window_px = 1 + 2 * static_cast<int>(rng() % 40);
    p.edge.log_sigma = 0.3 + (rng() % 50) / 10.0;
    p.edge.canny_sigma = (rng() % 30) / 10.0;
  }
  return p;
}

TEST(SegmentFuzz, RandomFramesThroughEveryMethodNeverCrash) {
  std::mt19937_64 rng(20240613);
  const auto& methods = rice::all_segment_methods();
  int frames_run = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // Mostly small frames (edge cases of the tile grid and windows), some
    // larger; a third of them strided views into a bigger buffer.
    const bool large = trial % 50 == 0;
    const int width = 1 + static_cast<int>(rng() % (large ? 400 : 40));
    const int height = 1 + static_cast<int>(rng() % (large ? 300 : 40));
    cv::Mat frame = random_frame(rng, width, height, static_cast<int>(rng() % 6));
    cv::Mat parent;
    if (trial % 3 == 0) {
      parent = cv::Mat(height + 2, width + 7, CV_8UC1, cv::Scalar(255));
      frame.copyTo(parent(cv::Rect(3, 1, width, height)));
      frame = parent(cv::Rect(3, 1, width, height));
    }
    const rice::SegmentMethod method = methods[trial % methods.size()];
    const rice::SegmentParams params = random_params(rng, method);
    cv::Mat binary;
    rice::segment_frame(frame, params, binary);
    ASSERT_EQ(binary.size(), frame.size());
    ASSERT_EQ(binary.type(), CV_8UC1);
    const auto objects = rice::extract_objects(binary, rice::PostFilterParams{});
    for (const auto& o : objects) ASSERT_FALSE(o.contour.empty());
    const rice::SegmentationScores s = rice::score_segmentation(binary, binary, cv::Rect(0, 0, frame.cols, frame.rows));
    ASSERT_EQ(s.misclassification, 0.0);
    ++frames_run;
  }
  EXPECT_EQ(frames_run, 3000);
}

TEST(SegmentFuzz, EmptyFramesOfEverySizeGiveNoForeground) {
  // Constant frames at every level and size: one histogram peak, so no method
  // may find anything.
  std::mt19937_64 rng(7);
  for (rice::SegmentMethod method : rice::all_segment_methods()) {
    for (int trial = 0; trial < 40; ++trial) {
      const int width = 1 + static_cast<int>(rng() % 64);
      const int height = 1 + static_cast<int>(rng() % 64);
      const cv::Mat frame(height, width, CV_8UC1, cv::Scalar(static_cast<int>(rng() % 256)));
      rice::SegmentParams p;
      p.method = method;
      cv::Mat binary;
      rice::segment_frame(frame, p, binary);
      ASSERT_EQ(cv::countNonZero(binary), 0) << rice::to_string(method) << " " << width << "x" << height;
    }
  }
}

// 16-bit frames (grey_binning.h): the fuzz frames scaled to a random bit
// depth and offset, random 16-bit noise over a random span (bins of 1 to 256
// counts), the container's extremes; a third strided.
cv::Mat random_frame16(std::mt19937_64& rng, int width, int height) {
  cv::Mat frame(height, width, CV_16UC1);
  switch (rng() % 4) {
    case 0: {
      const int bits = 9 + static_cast<int>(rng() % 8);
      random_frame(rng, width, height, static_cast<int>(rng() % 6)).convertTo(frame, CV_16U, ((1 << bits) - 1) / 255.0);
      break;
    }
    case 1: {
      const int low = static_cast<int>(rng() % 65536);
      const int span = 1 + static_cast<int>(rng() % (65536 - low));
      cv::randu(frame, low, low + span);
      break;
    }
    case 2:
      frame.setTo(rng() % 2 ? 65535 : 0);
      frame.at<uint16_t>(static_cast<int>(rng() % height), static_cast<int>(rng() % width)) =
          static_cast<uint16_t>(rng() % 65536);  // one hot or dead pixel
      break;
    default:
      random_frame(rng, width, height, static_cast<int>(rng() % 6)).convertTo(frame, CV_16U, 1.0,
                                                                              static_cast<double>(rng() % 65280));
      break;
  }
  return frame;
}

TEST(SegmentFuzz, RandomSixteenBitFramesThroughEveryMethodNeverCrash) {
  std::mt19937_64 rng(20261213);
  const auto& methods = rice::all_segment_methods();
  for (int trial = 0; trial < 1500; ++trial) {
    const bool large = trial % 50 == 0;
    const int width = 1 + static_cast<int>(rng() % (large ? 400 : 40));
    const int height = 1 + static_cast<int>(rng() % (large ? 300 : 40));
    cv::Mat frame = random_frame16(rng, width, height);
    cv::Mat parent;
    if (trial % 3 == 0) {
      parent = cv::Mat(height + 2, width + 7, CV_16UC1, cv::Scalar(65535));
      frame.copyTo(parent(cv::Rect(3, 1, width, height)));
      frame = parent(cv::Rect(3, 1, width, height));
    }
    const rice::SegmentMethod method = methods[trial % methods.size()];
    cv::Mat binary;
    rice::segment_frame(frame, random_params(rng, method), binary);
    ASSERT_EQ(binary.size(), frame.size());
    ASSERT_EQ(binary.type(), CV_8UC1);
    for (const auto& o : rice::extract_objects(binary, rice::PostFilterParams{})) ASSERT_FALSE(o.contour.empty());
  }
}

TEST(SegmentFuzz, ConstantSixteenBitFramesOfEverySizeGiveNoForeground) {
  std::mt19937_64 rng(8);
  for (rice::SegmentMethod method : rice::all_segment_methods()) {
    for (int trial = 0; trial < 30; ++trial) {
      const int width = 1 + static_cast<int>(rng() % 64);
      const int height = 1 + static_cast<int>(rng() % 64);
      const cv::Mat frame(height, width, CV_16UC1, cv::Scalar(static_cast<int>(rng() % 65536)));
      rice::SegmentParams p;
      p.method = method;
      cv::Mat binary;
      rice::segment_frame(frame, p, binary);
      ASSERT_EQ(cv::countNonZero(binary), 0) << rice::to_string(method) << " " << width << "x" << height;
    }
  }
}

}  // namespace
