#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>

#include "segment/grey_binning.h"

namespace {

using rice::GreyBinning;

cv::Mat ramp16(int from, int to) {  // one row, every level from..to
  cv::Mat m(1, to - from + 1, CV_16UC1);
  for (int i = 0; i <= to - from; ++i) m.at<uint16_t>(0, i) = static_cast<uint16_t>(from + i);
  return m;
}

TEST(GreyBinning, BinsAreTheSmallestPowerOfTwoThatFitsTheOccupiedRangeIn256) {
  // Range 0..255: one count per bin. 0..256: 257 levels need bins of 2.
  EXPECT_EQ(rice::occupied_range_binning(ramp16(0, 255)).shift, 0);
  EXPECT_EQ(rice::occupied_range_binning(ramp16(0, 256)).shift, 1);
  // A Mono12 frame over its whole range: 4096 levels in 256 bins of 16.
  const GreyBinning mono12 = rice::occupied_range_binning(ramp16(0, 4095));
  EXPECT_EQ(mono12.offset, 0);
  EXPECT_EQ(mono12.shift, 4);
  // The whole 16-bit range: bins of 256 (the top byte).
  EXPECT_EQ(rice::occupied_range_binning(ramp16(0, 65535)).shift, 8);
  // Low-contrast content high up: offset at the minimum, a count per bin.
  const GreyBinning high = rice::occupied_range_binning(ramp16(30000, 30200));
  EXPECT_EQ(high.offset, 30000);
  EXPECT_EQ(high.shift, 0);
  // Levels that occur only every 8th count (digital gain x8): bins of 8, not 1.
  cv::Mat comb(1, 30, CV_16UC1);
  for (int i = 0; i < 30; ++i) comb.at<uint16_t>(0, i) = static_cast<uint16_t>(800 + 8 * i);
  EXPECT_EQ(rice::occupied_range_binning(comb).shift, 3);
  // ... but dense levels within 256 counts keep a bin per count.
  cv::Mat dense(1, 200, CV_16UC1);
  for (int i = 0; i < 200; ++i) dense.at<uint16_t>(0, i) = static_cast<uint16_t>(1000 + i / 2);
  EXPECT_EQ(rice::occupied_range_binning(dense).shift, 0);
  // Two levels only (a noise-free drawing), 100 counts apart: a contrast, not
  // a quantum; kept a count per bin.
  cv::Mat two(1, 10, CV_16UC1, cv::Scalar(40000));
  two.colRange(5, 10).setTo(40100);
  EXPECT_EQ(rice::occupied_range_binning(two).shift, 0);
  // Constant frame.
  const GreyBinning flat = rice::occupied_range_binning(cv::Mat(3, 3, CV_16UC1, cv::Scalar(777)));
  EXPECT_EQ(flat.offset, 777);
  EXPECT_EQ(flat.shift, 0);
}

TEST(GreyBinning, BinIsTheLevelAboveTheOffsetShiftedAndClamped) {
  const cv::Mat levels = ramp16(0, 65535);
  for (int shift = 0; shift <= 8; ++shift) {
    const GreyBinning b{1000, shift};
    cv::Mat binned;
    rice::bin_grey16(levels, b, binned);
    ASSERT_EQ(binned.type(), CV_8UC1);
    for (int p = 0; p <= 65535; ++p) {
      const int expected = p < 1000 ? 0 : std::min(255, (p - 1000) / (1 << shift));
      ASSERT_EQ(binned.at<uint8_t>(0, p), expected) << "p " << p << " shift " << shift;
    }
  }
}

TEST(GreyBinning, EightBitFramesScaledToMono12OrMono16BinBackExactly) {
  // p = round(v * (2^N - 1) / 255), as rice-fake-camera and cv::convertTo scale;
  // every occupied sub-range [lo, hi] of 0..255 bins back to v - lo.
  for (int bits : {12, 16}) {
    const double k = ((1 << bits) - 1) / 255.0;
    for (int lo : {0, 3, 14, 100}) {
      for (int hi : {lo + 1, lo + 60, lo + 127, lo + 128, 255}) {
        if (hi > 255) continue;
        cv::Mat v(1, hi - lo + 1, CV_8UC1);
        for (int i = 0; i <= hi - lo; ++i) v.at<uint8_t>(0, i) = static_cast<uint8_t>(lo + i);
        cv::Mat p;
        v.convertTo(p, CV_16U, k);
        const GreyBinning b = rice::occupied_range_binning(p);
        cv::Mat binned;
        rice::bin_grey16(p, b, binned);
        if (hi - lo < rice::kMinGapsForQuantum) {  // too few levels for a quantum: finer bins, levels apart
          for (int i = 1; i <= hi - lo; ++i) ASSERT_GT(binned.at<uint8_t>(0, i), binned.at<uint8_t>(0, i - 1));
          continue;
        }
        // One bin per 8-bit level (16 counts for Mono12, 256 for Mono16): exactly v - lo.
        EXPECT_EQ(b.shift, bits == 12 ? 4 : 8) << lo << ".." << hi;
        for (int i = 0; i <= hi - lo; ++i)
          ASSERT_EQ(binned.at<uint8_t>(0, i), i) << bits << " bits, v " << lo + i << ", range " << lo << ".." << hi;
      }
    }
  }
}

TEST(GreyBinning, BinThresholdIsTheSameCompareOnTheSixteenBitLevels) {
  // bin(p) > floor(t)  <=>  p > grey16_threshold(t), for every level and
  // thresholds on and between bin boundaries.
  const cv::Mat levels = ramp16(0, 65535);
  for (const GreyBinning b : {GreyBinning{0, 4}, GreyBinning{312, 0}, GreyBinning{5000, 8}, GreyBinning{17, 3}}) {
    cv::Mat binned;
    rice::bin_grey16(levels, b, binned);
    for (double t : {0.0, 0.5, 41.0, 41.99, 127.3, 254.0, 254.9}) {
      const int t16 = rice::grey16_threshold(t, b);
      for (int p = 0; p <= 65535; ++p) {
        // Past bin 255 the bins clamp; grey16_threshold is only meaningful inside the range.
        if (p > b.offset + (256 << b.shift) - 1) break;
        ASSERT_EQ(binned.at<uint8_t>(0, p) > std::floor(t), p > t16) << "p " << p << " t " << t;
      }
    }
  }
  EXPECT_EQ(rice::grey16_threshold(-1.0, GreyBinning{100, 2}), -1);
  // By hand: offset 100, bins of 4, t = 10.5: bins 11.. are counts 144..
  EXPECT_EQ(rice::grey16_threshold(10.5, GreyBinning{100, 2}), 143);
}

TEST(GreyBinning, LevelsInBinUnitsAreExact) {
  const cv::Mat levels = ramp16(0, 65535);
  const GreyBinning b{1234, 3};
  cv::Mat real;
  rice::grey16_in_bin_units(levels, b, real);
  ASSERT_EQ(real.type(), CV_32FC1);
  for (int p = 0; p <= 65535; ++p) ASSERT_EQ(real.at<float>(0, p), (p - 1234) / 8.0f) << p;
}

TEST(GreyBinning, RefusesWrongFramesAndBinnings) {
  cv::Mat out;
  EXPECT_THROW(rice::occupied_range_binning(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(rice::occupied_range_binning(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(rice::bin_grey16(cv::Mat(4, 4, CV_16UC3), GreyBinning{}, out), std::invalid_argument);
  EXPECT_THROW(rice::bin_grey16(cv::Mat(4, 4, CV_16UC1), GreyBinning{0, 9}, out), std::invalid_argument);
  EXPECT_THROW(rice::grey16_in_bin_units(cv::Mat(4, 4, CV_16UC1), GreyBinning{-1, 0}, out), std::invalid_argument);
}

TEST(GreyBinning, StridedViewBinsLikeAContinuousCopy) {
  cv::Mat parent(40, 1361 + 5, CV_16UC1);
  cv::randu(parent, 0, 4096);
  const cv::Mat view = parent(cv::Rect(3, 2, 1361, 30));
  const GreyBinning b = rice::occupied_range_binning(view);
  cv::Mat a, c;
  rice::bin_grey16(view, b, a);
  rice::bin_grey16(view.clone(), b, c);
  EXPECT_EQ(cv::countNonZero(a != c), 0);
}

}  // namespace
