// SMOOTHHYBRIDHIST (§3.3.1): Otsu per tile, empty tiles found by the peak
// detector, the grid of tile thresholds smoothed by a Gaussian and
// interpolated per pixel.
#pragma once

#include <opencv2/core.hpp>

namespace rice {

struct SmoothHybridHistParams {
  int tiles_x = 8;              // §3.3.3: 8x8 tiles on 1360x1024
  int tiles_y = 8;
  double peak_eta = 0.002;      // §3.3.1: eta = 0.2 % of a tile's pixels
  int smooth_kernel = 7;        // §3.3.3: 7x7 Gaussian over the tile grid
  double smooth_sigma = 2.0;    // §3.3.3: sigma = 2
};

// The threshold of every tile, before and after smoothing.
struct TileThresholds {
  cv::Mat otsu;          // CV_32F tiles_y x tiles_x; Otsu threshold, NaN for an empty tile
  cv::Mat has_foreground;// CV_8U tiles_y x tiles_x; 1 where the peak detector found two peaks
  cv::Mat smoothed;      // CV_32F tiles_y x tiles_x; after the Gaussian
  bool any_foreground = false;  // false: the frame is empty and yields no object
};

// Computes the tile thresholds of an 8-bit frame. Throws std::invalid_argument
// for an empty or non-CV_8UC1 frame or invalid parameters.
TileThresholds compute_tile_thresholds(const cv::Mat& gray,
                                       const SmoothHybridHistParams& params);

// Writes the binary foreground (255) / background (0) image of gray using the
// per-pixel bilinear interpolation of the smoothed tile thresholds.
void apply_tile_thresholds(const cv::Mat& gray, const TileThresholds& thresholds,
                           cv::Mat& binary);

// compute_tile_thresholds then apply_tile_thresholds.
void segment_smooth_hybrid_hist(const cv::Mat& gray, const SmoothHybridHistParams& params,
                                cv::Mat& binary);

}  // namespace rice
