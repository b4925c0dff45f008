// The centre of the main mode of a sample that other modes contaminate (whole
// kernels among broken ones, single kernels among touching pairs): start
// inside the mode, then repeatedly take the median of the values within
// [low m, high m] of the current estimate m. Used for the head length
// (head_length_estimator.h: one start, the window [0.75 m, infinity)) and the
// single-kernel limits (singles/singles_limits.h: sample_modes, every mode).
#pragma once

#include <cstddef>
#include <vector>

namespace rice {

// The q-quantile (0 <= q <= 1) of sorted (ascending) values: the element of
// rank floor(q (n - 1)). NaN for an empty sample.
double sorted_quantile(const std::vector<double>& sorted, double q);

// Starting from start, up to `iterations` times: the median of the sorted
// (ascending, finite) values in [low m, high m] of the current estimate m;
// stops early when the window is empty or m stops moving (keeping the last m).
double windowed_median(const std::vector<double>& sorted, double start, double low, double high, int iterations);

// A mode of a sample: its centre, and how many values lie within
// [centre (1 - half_width), centre (1 + half_width)].
struct SampleMode {
  double centre = 0.0;
  size_t count = 0;
};

// The modes of sorted (ascending, finite) values: windowed_median with the
// window [m (1 - half_width), m (1 + half_width)] from each start quantile
// 0.05, 0.10, ..., 0.95. Each distinct centre once, ascending. A narrow window
// (0.1: whole kernels spread about 4 %) separates two whole kernel lengths
// 25 % apart, which a window of [0.8 m, 1.25 m] merges. Empty for an
// empty sample.
std::vector<SampleMode> sample_modes(const std::vector<double>& sorted, double half_width, int iterations);

}  // namespace rice
