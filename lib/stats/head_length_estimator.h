// The variety's whole-kernel length estimated from the stream, so that tau =
// 3/4 of it (thesis §4.1) follows a change of variety without reconfiguration.
//
// The statistic: broken kernels are at most 3/4 of a whole kernel and whole
// kernels lie within about +-20 % of their mean, so the whole kernels form the
// upper mode of the length distribution. Start from the 90th percentile of
// the recent lengths (inside the upper mode whenever fewer than 90 % of the
// kernels are broken... and in practice up to 40 % broken with room to spare),
// then repeatedly take the median of the lengths within [0.8 L, 1.25 L]: a
// window that holds the whole kernels and excludes every broken one shorter
// than 0.8 L. Three iterations settle it.
#pragma once

#include <cstddef>
#include <deque>

#include "sorted_window.h"

namespace rice {

struct HeadLengthEstimatorParams {
  size_t window = 5000;       // the most recent measured kernels used
  size_t min_kernels = 200;   // below this, no estimate
  double low = 0.8;           // window around the current estimate, as fractions of it
  double high = 1.25;
  int iterations = 3;
};

class HeadLengthEstimator {
 public:
  // Throws std::invalid_argument for nonsense parameters.
  explicit HeadLengthEstimator(const HeadLengthEstimatorParams& params = {});
  void add(double length_mm);  // NaN and non-positive lengths are ignored
  size_t size() const { return lengths_.size(); }
  // NaN until min_kernels lengths have been seen.
  double estimate() const;

 private:
  HeadLengthEstimatorParams params_;
  std::deque<double> lengths_;  // in arrival order, for the eviction
  SortedWindow sorted_lengths_;  // the same, ascending (robust_mode.h reads sorted values)
};

}  // namespace rice
