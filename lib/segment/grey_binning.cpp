#include "grey_binning.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rice {

namespace {

void validate_frame(const cv::Mat& gray16, const char* function) {
  if (gray16.empty()) throw std::invalid_argument(std::string(function) + ": gray16 is empty");
  if (gray16.type() != CV_16UC1) {
    throw std::invalid_argument(std::string(function) + ": gray16 must be CV_16UC1 (16-bit, one channel)");
  }
}

void validate(const GreyBinning& binning, const char* function) {
  if (binning.shift < 0 || binning.shift > 8 || binning.offset < 0 || binning.offset > 65535) {
    throw std::invalid_argument(std::string(function) +
                                ": GreyBinning needs shift in 0..8 and offset in 0..65535, got " +
                                std::to_string(binning.shift) + " and " + std::to_string(binning.offset));
  }
}

}  // namespace

GreyBinning occupied_range_binning(const cv::Mat& gray16) {
  validate_frame(gray16, "occupied_range_binning");
  // Which levels occur (a store per pixel, no read-modify-write chain).
  std::vector<uint8_t> occurs(65536, 0);
  for (int y = 0; y < gray16.rows; ++y) {
    const uint16_t* row = gray16.ptr<uint16_t>(y);
    for (int x = 0; x < gray16.cols; ++x) occurs[row[x]] = 1;
  }
  int min_level = 0;
  while (!occurs[min_level]) ++min_level;
  int max_level = 65535;
  while (!occurs[max_level]) --max_level;
  // Gaps between neighbouring levels that occur, as a count per gap size.
  std::vector<int> gap_count(65536, 0);
  int gaps = 0;
  for (int level = min_level, previous = min_level; level <= max_level; ++level) {
    if (!occurs[level] || level == min_level) continue;
    ++gap_count[level - previous];
    ++gaps;
    previous = level;
  }

  GreyBinning binning;
  binning.offset = min_level;
  const int range = max_level - min_level;
  while ((range >> binning.shift) > 255) ++binning.shift;
  // Bins no finer than the data's own levels (see the header): the median gap
  // between neighbouring levels that occur, when there are enough of them
  // (kMinGapsForQuantum) to call it a quantum rather than a contrast.
  if (gaps >= kMinGapsForQuantum) {
    int median_gap = 1;
    for (int seen = 0; median_gap < 65536; ++median_gap) {
      seen += gap_count[median_gap];
      if (2 * seen >= gaps) break;
    }
    while (binning.shift < 8 && (2 << binning.shift) <= median_gap) ++binning.shift;
  }
  return binning;
}

void bin_grey16(const cv::Mat& gray16, const GreyBinning& binning, cv::Mat& binned) {
  validate_frame(gray16, "bin_grey16");
  validate(binning, "bin_grey16");
  binned.create(gray16.size(), CV_8UC1);
  const uint16_t offset = static_cast<uint16_t>(binning.offset);
  const int shift = binning.shift;
  const int width = gray16.cols;
  for (int y = 0; y < gray16.rows; ++y) {
    const uint16_t* in = gray16.ptr<uint16_t>(y);
    uint8_t* out = binned.ptr<uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      const uint16_t above = in[x] > offset ? static_cast<uint16_t>(in[x] - offset) : 0;  // saturating
      const uint16_t bin = static_cast<uint16_t>(above >> shift);
      out[x] = static_cast<uint8_t>(bin < 255 ? bin : 255);
    }
  }
}

void grey16_in_bin_units(const cv::Mat& gray16, const GreyBinning& binning, cv::Mat& levels) {
  validate_frame(gray16, "grey16_in_bin_units");
  validate(binning, "grey16_in_bin_units");
  const double scale = std::ldexp(1.0, -binning.shift);
  gray16.convertTo(levels, CV_32F, scale, -binning.offset * scale);
}

int grey16_threshold(double t, const GreyBinning& binning) {
  if (t < 0.0) return -1;
  return binning.offset + ((static_cast<int>(std::floor(t)) + 1) << binning.shift) - 1;
}

}  // namespace rice
