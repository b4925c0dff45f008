// The variety's whole-kernel length estimated from the stream, so that tau =
// 3/4 of it (thesis §4.1) follows a change of variety without reconfiguration.
//
// The statistic is the standards' definition read as a fixed point: a kernel
// is broken when it is shorter than 3/4 of the whole-kernel length L, and L
// is the median length of the kernels that are not broken, so
// L = median{ x : x >= 3/4 L }. Starting from the 90th percentile of the
// recent lengths (among the whole kernels whenever fewer than 90 % are
// broken), the median of the kernels at least 3/4 of the current L is taken
// until L stops moving; the map is monotone in L, so the steps go one way and
// stop at the fixed point nearest the start.
//
// The estimator before (the median within [0.8 L, 1.25 L], three times) took
// the upper length mode: where a lot's whole kernels are of two lengths (the
// Koklu set's "Jasmine" photos are a fifth of a 7.5 mm kernel among 5.6 mm
// ones) it often locked onto the longer one, 6.96 mm against the whole
// kernels' median of 5.59 mm, and read 23 % broken against 11 %
// (docs/statistics.md, "Whole-kernel length from the stream"). With no upper bound
// every whole kernel counts, as the definition has it; a false single of two
// kernels end to end is one more long value, which the median barely feels.
// A blend of two varieties is not one lot: where the shorter one's whole
// kernels are all under 3/4 of the longer's (Karacadag, 4.45 mm, with
// Basmati, 7.55) the fixed point is the longer variety's length, as before;
// where its longest reach over that (Arborio, 5.39 mm, is 0.72 of Basmati)
// it is the blend's own median (5.77 mm on that blend: docs/real-kernels.md).
// The mixed_lot warning tells either.
#pragma once

#include <cstddef>
#include <deque>

#include "sorted_window.h"

namespace rice {

struct HeadLengthEstimatorParams {
  size_t window = 5000;       // the most recent measured kernels used
  size_t min_kernels = 200;   // below this, no estimate
  double whole_share = 0.75;  // a kernel at least this share of L is whole (the standards' 3/4, tau's share)
  int max_iterations = 64;    // a bound only: the fixed point is reached in a few steps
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
