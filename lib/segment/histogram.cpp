#include "histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rice {

int otsu_threshold(const Histogram256& histogram) {
  double total_count = 0.0;
  double total_sum = 0.0;
  int first_occupied = -1;
  int last_occupied = -1;
  for (int i = 0; i < 256; ++i) {
    if (histogram[i] == 0) continue;
    total_count += histogram[i];
    total_sum += static_cast<double>(i) * histogram[i];
    if (first_occupied < 0) first_occupied = i;
    last_occupied = i;
  }
  if (first_occupied < 0 || first_occupied == last_occupied) return -1;

  // Between-class variance times total_count^2:
  // (N * s0 - n0 * S)^2 / (n0 * (N - n0)), with n0, s0 the count and grey sum of {<= t}.
  // Only t in [first_occupied, last_occupied - 1] leaves both classes non-empty.
  double below_count = 0.0;
  double below_sum = 0.0;
  double best_variance = -1.0;
  int best_first = -1;
  int best_last = -1;
  double variance = 0.0;
  for (int t = first_occupied; t < last_occupied; ++t) {
    // An empty bin leaves n0 and s0, and so the variance, as they were (the
    // first bin is occupied): no division for it.
    if (histogram[t] != 0) {
      below_count += histogram[t];
      below_sum += static_cast<double>(t) * histogram[t];
      const double spread = total_count * below_sum - below_count * total_sum;
      variance = spread * spread / (below_count * (total_count - below_count));
    }
    if (variance > best_variance) {
      best_variance = variance;
      best_first = best_last = t;
    } else if (variance == best_variance && best_last == t - 1) {
      // An empty bin leaves n0 and s0 unchanged, so a gap between the classes
      // gives a run of bit-identical maxima; extend the run.
      best_last = t;
    }
  }
  // Middle of the run (rounded down): the threshold sits halfway across an
  // empty gap instead of hugging the darker class.
  return (best_first + best_last) / 2;
}

HistogramPeaks detect_histogram_peaks(const Histogram256& histogram, double eta) {
  if (!std::isfinite(eta) || eta < 0.0 || eta >= 1.0) {
    throw std::invalid_argument("detect_histogram_peaks: eta must be a fraction in [0, 1), got " +
                                std::to_string(eta));
  }
  HistogramPeaks peaks;
  double total_count = 0.0;
  for (uint32_t count : histogram) total_count += count;
  if (total_count == 0.0) return peaks;

  // §3.3.1 steps 1-2: normalise, then 3-bin moving mean. At the end bins the
  // window is cut to the bins that exist (H(0) = (h0 + h1) / 2), so a
  // background clipped at 0 or kernels saturated at 255 keep their height.
  // An empty window is 0 (the same as dividing it); most bins of a tile
  // are. The inner bins in one loop without bounds to work out, which the
  // compiler vectorises (the same sums and divisions, bin by bin).
  double smoothed[256];
  double level[256];
  for (int i = 0; i < 256; ++i) level[i] = histogram[i];
  const auto mean_of = [](double sum, double bins_times_total) { return sum == 0.0 ? 0.0 : sum / bins_times_total; };
  smoothed[0] = mean_of((0.0 + level[0]) + level[1], 2 * total_count);
  const double three_totals = 3 * total_count;
  for (int i = 1; i < 255; ++i) smoothed[i] = mean_of(((0.0 + level[i - 1]) + level[i]) + level[i + 1], three_totals);
  smoothed[255] = mean_of((0.0 + level[254]) + level[255], 2 * total_count);

  // §3.3.1 step 3: left to right, a local maximum above eta: higher than the
  // bin before it and followed by a descent. The descent may come after a
  // flat top: the 3-bin mean turns a one-bin spike (a noise-free background
  // or kernel level) into three equal bins, which the thesis's strict
  // H(i) > H(i + 1) would never accept. A flat top is reported at its left
  // end, where the right-to-left scan also stops. An end bin needs no
  // neighbour beyond the range; a histogram flat from end to end has no peak.
  for (int i = 0; i < 256; ++i) {
    if (!(smoothed[i] > eta) || (i > 0 && !(smoothed[i] > smoothed[i - 1]))) continue;
    int top_end = i;
    while (top_end < 255 && smoothed[top_end + 1] == smoothed[i]) ++top_end;
    const bool descends = top_end == 255 || smoothed[top_end + 1] < smoothed[i];
    if (descends && !(i == 0 && top_end == 255)) {
      peaks.left_bin = i;
      break;
    }
  }
  // §3.3.1 step 4: right to left, the first bin above eta that rises from its
  // left neighbour. Bin 0 has none, so it never qualifies: a histogram falling
  // all the way from bin 0 has its one peak found by the left scan.
  for (int i = 255; i >= 1; --i) {
    if (smoothed[i] > eta && smoothed[i] > smoothed[i - 1]) {
      peaks.right_bin = i;
      break;
    }
  }

  const bool found_left = peaks.left_bin >= 0;
  const bool found_right = peaks.right_bin >= 0;
  // Two distinct maxima are two peaks only with a valley between them (see the
  // header): the bumpy top of one broad background peak is not two classes.
  bool valley = false;
  if (found_left && found_right && peaks.left_bin < peaks.right_bin) {
    const double lower_peak = std::min(smoothed[peaks.left_bin], smoothed[peaks.right_bin]);
    for (int i = peaks.left_bin + 1; i < peaks.right_bin && !valley; ++i) {
      valley = smoothed[i] <= kPeakValleyFraction * lower_peak;
    }
  }
  if (valley) {
    peaks.count = 2;
  } else if (found_left || found_right) {
    peaks.count = 1;
  }
  return peaks;
}

BackgroundNoise estimate_background_noise(const Histogram256& histogram, int threshold) {
  BackgroundNoise noise;
  const int last_background = std::min(threshold, 255);
  double below = 0.0;
  for (int i = 0; i <= last_background; ++i) below += histogram[i];
  if (below == 0.0) return noise;
  // Median and MAD of the pixels <= threshold.
  int median = 0;
  for (double seen = 0.0; median <= last_background; ++median) {
    seen += histogram[median];
    if (2.0 * seen >= below) break;
  }
  int mad = 0;
  for (double within = histogram[median]; 2.0 * within < below; ) {
    ++mad;
    if (median - mad >= 0) within += histogram[median - mad];
    if (median + mad <= last_background) within += histogram[median + mad];
  }
  constexpr double kMadToSigma = 1.4826;
  constexpr double kClipSigmas = 3.0;
  constexpr double kClippedSdShare = 0.9866;  // sd of a Gaussian cut at +-3 sd, in sd
  const double rounding_sigma = 1.0 / std::sqrt(12.0);
  double level = median;
  // At least one bin to start with: a MAD of 0 (half of the pixels in one
  // bin, or a threshold below the peak's top) would otherwise freeze the
  // window on one bin. The rounds widen a window that is too narrow (a
  // Gaussian cut at +-3 estimates has a larger sd than the estimate until the
  // estimate is its sd) and narrow one that is too wide.
  double sigma = std::max(kMadToSigma * mad, 1.0);
  int window_low = -1, window_high = -1;
  for (int round = 0; round < 20; ++round) {
    const int low = std::max(0, static_cast<int>(std::ceil(level - kClipSigmas * sigma)));
    const int high = std::min(255, static_cast<int>(std::floor(level + kClipSigmas * sigma)));
    if (low == window_low && high == window_high) break;
    window_low = low;
    window_high = high;
    double n = 0.0, sum = 0.0;
    for (int i = low; i <= high; ++i) {
      n += histogram[i];
      sum += static_cast<double>(i) * histogram[i];
    }
    if (n == 0.0) break;
    const double mean = sum / n;
    double squares = 0.0;
    for (int i = low; i <= high; ++i) squares += (i - mean) * (i - mean) * histogram[i];
    level = mean;
    sigma = std::max(std::sqrt(squares / n) / kClippedSdShare, rounding_sigma);
  }
  noise.level = level;
  noise.sigma = sigma;
  return noise;
}

int foreground_threshold(const Histogram256& histogram, double eta) {
  if (detect_histogram_peaks(histogram, eta).count < 2) return -1;
  const int threshold = otsu_threshold(histogram);
  if (threshold < 0) return -1;
  double above = 0.0, above_sum = 0.0;
  for (int i = threshold + 1; i < 256; ++i) {
    above += histogram[i];
    above_sum += static_cast<double>(i) * histogram[i];
  }
  if (above == 0.0) return -1;
  const BackgroundNoise background = estimate_background_noise(histogram, threshold);
  const double contrast = above_sum / above - background.level;
  return contrast >= kMinForegroundContrastToNoise * background.sigma ? threshold : -1;
}

}  // namespace rice
