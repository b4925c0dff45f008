// The centre of the main mode of a sample that other modes contaminate (whole
// kernels among broken ones, single kernels among touching pairs): start
// inside the mode, then repeatedly take the median of the values within
// [low m, high m] of the current estimate m. Used for the head length
// (head_length_estimator.h) and the single-kernel limits (singles/singles_limits.h).
#pragma once

#include <cstddef>
#include <vector>

#include "median.h"

namespace rice {

// The q-quantile (0 <= q <= 1) of values: the element of rank floor(q (n - 1))
// of the sorted values. NaN for an empty sample. values is reordered.
double quantile_of(std::vector<double>& values, double q);

// Starting from start, `iterations` times: the median of the values in
// [low m, high m]; stops early when the window is empty (keeping the last m).
double windowed_median(const std::vector<double>& values, double start, double low, double high, int iterations);

// A mode of a sample: its centre, and how many values lie within
// [centre (1 - half_width), centre (1 + half_width)].
struct SampleMode {
  double centre = 0.0;
  size_t count = 0;
};

// The modes of sorted (ascending, finite) values: from each start quantile
// 0.05, 0.10, ..., 0.95, the median of the values within the relative window
// [m (1 - half_width), m (1 + half_width)] of the current estimate m, until it
// stops moving or `iterations` times. Each distinct centre once, ascending. A
// narrow window (0.1: whole kernels spread about 4 %) separates two whole
// kernel lengths 25 % apart, which the [0.8, 1.25] window of windowed_median
// merges. Empty for an empty sample.
std::vector<SampleMode> sample_modes(const std::vector<double>& sorted, double half_width, int iterations);

}  // namespace rice
