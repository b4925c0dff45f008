// 16-bit frames (Mono10/12/16 cameras, GStreamer GRAY16_LE) for the
// segmentation methods, whose parameters and histograms are in 8-bit grey
// levels (§3.3: 256-bin histograms, peak eta per bin, Sauvola's R = 128, ...).
//
// Design (docs/segmentation.md, "16-bit frames"): a 16-bit frame is binned
// over its own occupied range, [min, max] of its pixels, into at most 256
// bins of 2^shift counts each:
//   bin(p) = (p - offset) >> shift,   offset = min,   (max - min) >> shift <= 255,
// shift the smallest that fits the range, raised (up to 8) while a bin would
// be narrower than half the data's own quantum: the median gap between
// neighbouring levels that occur, when the frame has at least
// kMinGapsForQuantum such gaps. Data that occupies only every k-th count (an
// 8-bit frame scaled up, a camera's digital gain) would otherwise give a comb
// of one-bin spikes whose empty bins the §3.3.1 peak detector takes for
// valleys between classes, so that a frame of noise alone would pass the
// empty-frame test. A frame of a few levels only (a noise-free drawing) has
// too few gaps for a quantum: its gaps are contrasts, kept at full resolution.
// The histogram methods run on the bins, which is exact with respect to the
// 16-bit pixels: a bin threshold t (foreground: bin > floor(t)) is the 16-bit
// threshold grey16_threshold(t) = offset + (floor(t) + 1) * 2^shift - 1
// (foreground: p > it), so no pixel is compared at a coarser level than its
// bin. Nothing is truncated to the container's top byte:
//   - a Mono12 frame (0..4095) spanning 4000 counts gets bins of 16 counts,
//     the resolution an 8-bit camera has over its 256 levels, not 256 counts
//     (which would turn it into a near-black 8-bit frame of levels 0..15);
//   - content within 256 counts (low contrast, or a Mono16 frame whose levels
//     are 100 counts apart) gets shift 0: every count is its own bin;
//   - an 8-bit frame v scaled to 16 bits by p = round(v * k) with
//     k = (2^N - 1) / 255 (N = 12 or 16) bins back to exactly v - min(v)
//     (bins of 16 counts for N = 12, 256 for N = 16, by the quantum rule).
// The range is the exact min and max, not a percentile: deterministic and
// exact for the cases above; one hot pixel at 65535 beside content at 0..4095
// widens the bins to 256 counts (8-bit resolution of the whole container, no
// worse than a Mono8 camera).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace rice {

// Fewer gaps between occurring levels than this: no quantum (see above).
constexpr int kMinGapsForQuantum = 4;

struct GreyBinning {
  int offset = 0;  // 16-bit level of bin 0's first count (the frame's minimum)
  int shift = 0;   // bins are 2^shift counts wide, 0..8
};

// The binning of a 16-bit frame (CV_16UC1, any row stride) over its occupied
// range, as above (one pass over the frame marking the levels that occur,
// then one over the 65536 levels).
// Throws std::invalid_argument for an empty or non-CV_16UC1 frame.
GreyBinning occupied_range_binning(const cv::Mat& gray16);

// binned(y, x) = min(255, (gray16(y, x) - offset) >> shift), 0 below offset;
// binned is (re)allocated as CV_8UC1 of gray16's size. Throws
// std::invalid_argument for an empty or non-CV_16UC1 frame or a shift outside
// 0..8.
void bin_grey16(const cv::Mat& gray16, const GreyBinning& binning, cv::Mat& binned);

// gray16 in bin units without rounding, (p - offset) / 2^shift, as CV_32FC1
// (exact: every 16-bit level and offset is a float, the division a power of
// two): for the methods that need no histogram (local and LoG thresholds).
void grey16_in_bin_units(const cv::Mat& gray16, const GreyBinning& binning, cv::Mat& levels);

// The 16-bit threshold equivalent to a threshold t in bin units: bin > floor(t)
// exactly when p > grey16_threshold(t). t < 0 (no split) stays -1.
int grey16_threshold(double t, const GreyBinning& binning);

}  // namespace rice
