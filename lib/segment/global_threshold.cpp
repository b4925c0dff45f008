#include "global_threshold.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rice {

namespace {

// First and last occupied bins, or -1 when the histogram is empty.
void occupied_range(const Histogram256& histogram, int& first, int& last) {
  first = last = -1;
  for (int i = 0; i < 256; ++i) {
    if (histogram[i] == 0) continue;
    if (first < 0) first = i;
    last = i;
  }
}

}  // namespace

int intermeans_threshold(const Histogram256& histogram) {
  int first = 0;
  int last = 0;
  occupied_range(histogram, first, last);
  if (first < 0 || first == last) return -1;
  double cumulative_count[256];
  double cumulative_sum[256];
  double count = 0.0;
  double sum = 0.0;
  for (int i = 0; i < 256; ++i) {
    count += histogram[i];
    sum += static_cast<double>(i) * histogram[i];
    cumulative_count[i] = count;
    cumulative_sum[i] = sum;
  }
  // Start from the mean: it lies in [first, last), so both classes are non-empty,
  // and each step keeps t in [first, last - 1] (the midpoint of two class means
  // is below the upper class's mean, which is at most last).
  int t = static_cast<int>(std::floor(sum / count));
  if (t >= last) t = last - 1;
  for (int step = 0; step < 256; ++step) {
    const double below_mean = cumulative_sum[t] / cumulative_count[t];
    const double above_mean = (sum - cumulative_sum[t]) / (count - cumulative_count[t]);
    const int next = static_cast<int>(std::floor(0.5 * (below_mean + above_mean)));
    if (next == t) break;
    t = next;
  }
  return t;
}

int minimum_error_threshold(const Histogram256& histogram) {
  int first = 0;
  int last = 0;
  occupied_range(histogram, first, last);
  if (first < 0 || first == last) return -1;
  double total_count = 0.0;
  double total_sum = 0.0;
  double total_square = 0.0;
  for (int i = first; i <= last; ++i) {
    total_count += histogram[i];
    total_sum += static_cast<double>(i) * histogram[i];
    total_square += static_cast<double>(i) * i * histogram[i];
  }
  constexpr double kQuantisationVariance = 1.0 / 12.0;
  double below_count = 0.0;
  double below_sum = 0.0;
  double below_square = 0.0;
  double best_criterion = std::numeric_limits<double>::infinity();
  int best_first = -1;
  int best_last = -1;
  for (int t = first; t < last; ++t) {
    below_count += histogram[t];
    below_sum += static_cast<double>(t) * histogram[t];
    below_square += static_cast<double>(t) * t * histogram[t];
    const double above_count = total_count - below_count;
    const double above_sum = total_sum - below_sum;
    const double above_square = total_square - below_square;
    const double p1 = below_count / total_count;
    const double p2 = above_count / total_count;
    const double mean1 = below_sum / below_count;
    const double mean2 = above_sum / above_count;
    // Variances from the sums, floored at 0 against rounding, plus the bin's own.
    const double var1 = std::max(0.0, below_square / below_count - mean1 * mean1) + kQuantisationVariance;
    const double var2 = std::max(0.0, above_square / above_count - mean2 * mean2) + kQuantisationVariance;
    // 2 (P ln s) = P ln s^2.
    const double criterion =
        1.0 + p1 * std::log(var1) + p2 * std::log(var2) - 2.0 * (p1 * std::log(p1) + p2 * std::log(p2));
    if (criterion < best_criterion) {
      best_criterion = criterion;
      best_first = best_last = t;
    } else if (criterion == best_criterion && best_last == t - 1) {
      best_last = t;  // an empty bin leaves every class statistic unchanged
    }
  }
  return (best_first + best_last) / 2;
}

}  // namespace rice
