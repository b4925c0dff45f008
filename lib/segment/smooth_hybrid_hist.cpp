#include "smooth_hybrid_hist.h"

#include <algorithm>
#include <cmath>
#include <climits>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "histogram.h"

namespace rice {

namespace {

void validate_frame(const cv::Mat& gray, const char* function) {
  if (gray.empty()) {
    throw std::invalid_argument(std::string(function) + ": gray is empty");
  }
  if (gray.type() != CV_8UC1) {
    throw std::invalid_argument(std::string(function) + ": gray must be CV_8UC1 (8-bit, one channel)");
  }
}

void validate(const SmoothHybridHistParams& params) {
  if (params.tiles_x < 1) {
    throw std::invalid_argument("SmoothHybridHistParams.tiles_x must be >= 1, got " +
                                std::to_string(params.tiles_x));
  }
  if (params.tiles_y < 1) {
    throw std::invalid_argument("SmoothHybridHistParams.tiles_y must be >= 1, got " +
                                std::to_string(params.tiles_y));
  }
  if (!std::isfinite(params.peak_eta) || params.peak_eta < 0.0 || params.peak_eta >= 1.0) {
    throw std::invalid_argument("SmoothHybridHistParams.peak_eta must be a fraction in [0, 1), got " +
                                std::to_string(params.peak_eta));
  }
  if (params.smooth_kernel < 1 || params.smooth_kernel % 2 == 0) {
    throw std::invalid_argument("SmoothHybridHistParams.smooth_kernel must be odd and >= 1, got " +
                                std::to_string(params.smooth_kernel));
  }
  if (!std::isfinite(params.smooth_sigma) || params.smooth_sigma <= 0.0) {
    throw std::invalid_argument("SmoothHybridHistParams.smooth_sigma must be > 0, got " +
                                std::to_string(params.smooth_sigma));
  }
}

// Gaussian-weighted mean of the Otsu thresholds of the non-empty tiles within
// `half` tiles of (row, col) (half < 0: the whole grid). NaN when none is.
// weight_of_d2[d2] = std::exp(-d2 / (2 sigma^2)) for every squared tile
// distance d2 the grid can hold (gaussian_weights), made once per frame.
std::vector<double> gaussian_weights(cv::Size grid, double sigma) {
  const int max_d2 = (grid.width - 1) * (grid.width - 1) + (grid.height - 1) * (grid.height - 1);
  std::vector<double> weight_of_d2(static_cast<size_t>(max_d2) + 1);
  for (int d2 = 0; d2 <= max_d2; ++d2)
    weight_of_d2[static_cast<size_t>(d2)] = std::exp(-static_cast<double>(d2) / (2.0 * sigma * sigma));
  return weight_of_d2;
}

float normalised_gaussian(const cv::Mat& otsu, const cv::Mat& has_foreground, int row, int col,
                          int half, const std::vector<double>& weight_of_d2) {
  const int row0 = half < 0 ? 0 : std::max(0, row - half);
  const int row1 = half < 0 ? otsu.rows - 1 : std::min(otsu.rows - 1, row + half);
  const int col0 = half < 0 ? 0 : std::max(0, col - half);
  const int col1 = half < 0 ? otsu.cols - 1 : std::min(otsu.cols - 1, col + half);
  // Weights relative to the nearest non-empty tile's (the same after
  // normalisation), so that a small sigma cannot underflow them all to zero.
  int nearest_d2 = -1;
  for (int r = row0; r <= row1; ++r) {
    for (int c = col0; c <= col1; ++c) {
      if (!has_foreground.at<uint8_t>(r, c)) continue;
      const int d2 = (r - row) * (r - row) + (c - col) * (c - col);
      if (nearest_d2 < 0 || d2 < nearest_d2) nearest_d2 = d2;
    }
  }
  if (nearest_d2 < 0) return std::numeric_limits<float>::quiet_NaN();
  double weighted_sum = 0.0;
  double weight_sum = 0.0;
  for (int r = row0; r <= row1; ++r) {
    for (int c = col0; c <= col1; ++c) {
      if (!has_foreground.at<uint8_t>(r, c)) continue;
      const int d2 = (r - row) * (r - row) + (c - col) * (c - col) - nearest_d2;
      const double weight = weight_of_d2[static_cast<size_t>(d2)];
      weighted_sum += weight * otsu.at<float>(r, c);
      weight_sum += weight;
    }
  }
  if (weight_sum <= 0.0) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(weighted_sum / weight_sum);
}

// Linear interpolation between tile centres along one image axis, clamped
// outside the first and last centre: pixel p gets
// (1 - weight[p]) * value[lower[p]] + weight[p] * value[lower[p] + 1],
// where the second term is absent when weight[p] == 0.
struct AxisInterpolation {
  std::vector<int> lower;
  std::vector<float> weight;
};

AxisInterpolation axis_interpolation(int length, int tiles) {
  AxisInterpolation interpolation;
  interpolation.lower.resize(length);
  interpolation.weight.resize(length);
  std::vector<double> centre(tiles);
  for (int t = 0; t < tiles; ++t) {
    const int start = tile_edge(length, tiles, t);
    const int end = tile_edge(length, tiles, t + 1);
    centre[t] = 0.5 * (start + end - 1);  // centre of the tile's pixel centres
  }
  int lower = 0;
  for (int p = 0; p < length; ++p) {
    while (lower + 1 < tiles && p >= centre[lower + 1]) ++lower;
    interpolation.lower[p] = lower;
    if (lower + 1 >= tiles || p <= centre[lower]) {
      interpolation.weight[p] = 0.0f;  // clamped: before the first or after the last centre
    } else {
      interpolation.weight[p] =
          static_cast<float>((p - centre[lower]) / (centre[lower + 1] - centre[lower]));
    }
  }
  return interpolation;
}

// Along x the threshold is piecewise linear between tile centres: piece
// [begin, end) has threshold(x) = V[lower] + (x - centre[lower]) * slope,
// with V the row's tile thresholds; slope is 0 on the clamped pieces before
// the first and after the last centre.
struct LinearPiece {
  int lower, begin, end;
  double offset;    // begin - centre[lower]
  double inv_span;  // 1 / (centre[lower + 1] - centre[lower]), 0 when clamped
};

// The interpolated compare, row by row (apply_tile_thresholds).
void apply_rows(const cv::Mat& gray, const cv::Mat& grid, const std::vector<LinearPiece>& pieces,
                                 const AxisInterpolation& along_y, cv::Mat& binary) {
  std::vector<float> column_threshold(grid.cols + 1);
  std::vector<uint8_t> row_threshold(gray.cols);
  constexpr int kFractionBits = 23;  // 8.23 fixed point: 255 * 2^23 < 2^31
  constexpr double kOne = 1 << kFractionBits;
  for (int y = 0; y < gray.rows; ++y) {
    // Vertical interpolation of the grid for this row, then horizontal
    // interpolation into an 8-bit threshold row. A grey level g is above a
    // real threshold t exactly when g > floor(t), so the compare is integer.
    const float* upper = grid.ptr<float>(along_y.lower[y]);
    const float* lower = grid.ptr<float>(std::min(along_y.lower[y] + 1, grid.rows - 1));
    const float weight_y = along_y.weight[y];
    for (int c = 0; c < grid.cols; ++c) {
      column_threshold[c] = weight_y == 0.0f ? upper[c] : upper[c] + weight_y * (lower[c] - upper[c]);
    }
    column_threshold[grid.cols] = column_threshold[grid.cols - 1];
    // Each piece in fixed point, stepping by the per-pixel slope: integer
    // adds that vectorise; the rounding drift over a piece stays below 1e-4
    // grey levels.
    const uint8_t* in = gray.ptr<uint8_t>(y);
    uint8_t* out = binary.ptr<uint8_t>(y);
    uint8_t* threshold_out = row_threshold.data();
    for (const LinearPiece& piece : pieces) {
      const double base = column_threshold[piece.lower];
      const double slope = (column_threshold[piece.lower + 1] - base) * piece.inv_span;
      const int32_t first = static_cast<int32_t>(std::lround((base + piece.offset * slope) * kOne));
      const int32_t step = static_cast<int32_t>(std::lround(slope * kOne));
      // Bounds in locals: the byte stores below may alias any memory, which
      // would otherwise force re-reading them and stop vectorisation.
      const int begin = piece.begin;
      const int end = piece.end;
      if (begin >= end) continue;
      // The levels at the piece's ends bound all of its levels (the value is
      // monotone along the piece). Where they are one level, or no pixel of
      // the piece lies between them, every pixel compares with the lower one
      // as with its own: a pixel above the lower level is above the upper one
      // too. Only the other pieces need the level of each pixel.
      const int64_t last_value = static_cast<int64_t>(first) + static_cast<int64_t>(end - 1 - begin) * step;
      if (last_value >= INT32_MIN && last_value <= INT32_MAX) {
        const int32_t level_first = std::max(first, 0) >> kFractionBits;
        const int32_t level_last = std::max(static_cast<int32_t>(last_value), 0) >> kFractionBits;
        const int32_t low = std::min(level_first, level_last), high = std::max(level_first, level_last);
        if (high <= 255) {
          bool between = false;
          if (high > low) {
            // low < g <= high, as one unsigned compare per pixel.
            const uint8_t band_start = static_cast<uint8_t>(low + 1), band_width = static_cast<uint8_t>(high - low);
            uint8_t any = 0;
            for (int x = begin; x < end; ++x) any |= static_cast<uint8_t>(in[x] - band_start) < band_width;
            between = any != 0;
          }
          if (!between) {
            const uint8_t level = static_cast<uint8_t>(low);
            for (int x = begin; x < end; ++x) out[x] = in[x] > level ? 255 : 0;
            continue;
          }
        }
      }
      // The value is first + k * step, kept as a running sum in uint32: SSE2
      // has no 32-bit multiply, and the sum vectorises as an induction
      // variable (1.5x faster apply, docs/performance.md). Inside the piece
      // the sum equals first + k * step exactly (within the grid's [0, 255]
      // range); the step after the last pixel may pass 2^31 (steep pieces of
      // tiny tiles; found by the fuzz test), which unsigned arithmetic wraps
      // without harm as that value is never used.
      uint32_t running = static_cast<uint32_t>(first);
      const uint32_t running_step = static_cast<uint32_t>(step);
      for (int x = begin; x < end; ++x) {
        const int32_t value = static_cast<int32_t>(running);
        threshold_out[x] = static_cast<uint8_t>(std::max(value, 0) >> kFractionBits);  // floor
        running += running_step;
      }
      for (int x = begin; x < end; ++x) out[x] = in[x] > threshold_out[x] ? 255 : 0;
    }
  }
}

}  // namespace

cv::Size tile_grid_size(cv::Size frame, const SmoothHybridHistParams& params) {
  validate(params);
  return cv::Size(std::min(params.tiles_x, std::max(frame.width, 1)),
                  std::min(params.tiles_y, std::max(frame.height, 1)));
}

TileThresholds compute_tile_thresholds(const cv::Mat& gray, const SmoothHybridHistParams& params) {
  validate_frame(gray, "compute_tile_thresholds");
  const cv::Size grid = tile_grid_size(gray.size(), params);
  const int tiles_x = grid.width;
  const int tiles_y = grid.height;

  const std::vector<Histogram256> histograms = compute_tile_histograms(gray, grid);

  TileThresholds thresholds;
  thresholds.otsu.create(tiles_y, tiles_x, CV_32F);
  thresholds.has_foreground = cv::Mat::zeros(tiles_y, tiles_x, CV_8U);
  thresholds.smoothed.create(tiles_y, tiles_x, CV_32F);
  for (int tile_row = 0; tile_row < tiles_y; ++tile_row) {
    for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
      const Histogram256& histogram = histograms[tile_row * tiles_x + tile_col];
      float otsu = std::numeric_limits<float>::quiet_NaN();
      // §3.3.1 peak detector, then the foreground class's contrast to the
      // background noise (foreground_threshold): otherwise an empty tile,
      // whose Otsu split would cut the background noise in two.
      const int t = foreground_threshold(histogram, params.peak_eta);
      if (t >= 0) {
        otsu = static_cast<float>(t);
        thresholds.has_foreground.at<uint8_t>(tile_row, tile_col) = 1;
        thresholds.any_foreground = true;
      }
      thresholds.otsu.at<float>(tile_row, tile_col) = otsu;
    }
  }

  // §3.3.1/§3.3.3 SMOOTHHYBRIDHIST: Gaussian over the tile grid, as a
  // normalised convolution over the non-empty tiles only (weights renormalised
  // over the tiles that are inside the grid and have a threshold). An empty
  // tile so takes its threshold from its non-empty neighbours instead of being
  // forced to background (see the header). If the kernel window holds no
  // non-empty tile, the same Gaussian over the whole grid is used.
  const int half = params.smooth_kernel / 2;
  const std::vector<double> weight_of_d2 = gaussian_weights(grid, params.smooth_sigma);
  for (int tile_row = 0; tile_row < tiles_y; ++tile_row) {
    for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
      float value = std::numeric_limits<float>::quiet_NaN();
      if (thresholds.any_foreground) {
        value = normalised_gaussian(thresholds.otsu, thresholds.has_foreground, tile_row, tile_col,
                                    half, weight_of_d2);
        if (std::isnan(value)) {
          value = normalised_gaussian(thresholds.otsu, thresholds.has_foreground, tile_row,
                                      tile_col, -1, weight_of_d2);
        }
      }
      thresholds.smoothed.at<float>(tile_row, tile_col) = value;
    }
  }
  return thresholds;
}

void apply_tile_thresholds(const cv::Mat& gray, const TileThresholds& thresholds, cv::Mat& binary) {
  validate_frame(gray, "apply_tile_thresholds");
  binary.create(gray.size(), CV_8UC1);
  if (!thresholds.any_foreground) {
    // Empty-frame guarantee: a frame without a kernel yields no object.
    binary.setTo(0);
    return;
  }
  const cv::Mat& grid = thresholds.smoothed;
  if (grid.empty() || grid.type() != CV_32F || grid.cols > gray.cols || grid.rows > gray.rows) {
    throw std::invalid_argument(
        "apply_tile_thresholds: thresholds.smoothed must be a CV_32F tile grid no larger than gray "
        "(use compute_tile_thresholds on a frame of the same size)");
  }
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const float value = grid.at<float>(r, c);
      if (!(value >= 0.0f && value <= 255.0f)) {
        throw std::invalid_argument(
            "apply_tile_thresholds: thresholds.smoothed must hold grey levels in [0, 255] when "
            "any_foreground is set");
      }
    }
  }

  std::vector<LinearPiece> pieces;  // along x (LinearPiece)
  {
    std::vector<double> centre(grid.cols);
    for (int c = 0; c < grid.cols; ++c) {
      centre[c] = 0.5 * (tile_edge(gray.cols, grid.cols, c) + tile_edge(gray.cols, grid.cols, c + 1) - 1);
    }
    const auto first_at_or_after = [](double position) { return static_cast<int>(std::ceil(position)); };
    pieces.push_back({0, 0, first_at_or_after(centre[0]), 0.0, 0.0});
    for (int c = 0; c + 1 < grid.cols; ++c) {
      const int begin = first_at_or_after(centre[c]);
      pieces.push_back({c, begin, first_at_or_after(centre[c + 1]), begin - centre[c],
                        1.0 / (centre[c + 1] - centre[c])});
    }
    pieces.push_back({grid.cols - 1, first_at_or_after(centre[grid.cols - 1]), gray.cols, 0.0, 0.0});
  }

  const AxisInterpolation along_y = axis_interpolation(gray.rows, grid.rows);
  apply_rows(gray, grid, pieces, along_y, binary);
}

void segment_smooth_hybrid_hist(const cv::Mat& gray, const SmoothHybridHistParams& params,
                                cv::Mat& binary) {
  const TileThresholds thresholds = compute_tile_thresholds(gray, params);
  apply_tile_thresholds(gray, thresholds, binary);
}

}  // namespace rice
