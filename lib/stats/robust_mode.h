// The centre of the main mode of a sample that other modes contaminate (whole
// kernels among broken ones, single kernels among touching pairs): start
// inside the mode, then repeatedly take the median of the values within
// [low m, high m] of the current estimate m. Used for the head length
// (head_length_estimator.h) and the single-kernel limits (singles/singles_limits.h).
#pragma once

#include <vector>

#include "median.h"

namespace rice {

// The q-quantile (0 <= q <= 1) of values: the element of rank floor(q (n - 1))
// of the sorted values. NaN for an empty sample. values is reordered.
double quantile_of(std::vector<double>& values, double q);

// Starting from start, `iterations` times: the median of the values in
// [low m, high m]; stops early when the window is empty (keeping the last m).
double windowed_median(const std::vector<double>& values, double start, double low, double high, int iterations);

}  // namespace rice
