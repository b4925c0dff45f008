// SMOOTHHYBRIDHIST (§3.3.1): Otsu per tile, empty tiles found by the peak
// detector, the grid of tile thresholds smoothed by a Gaussian and
// interpolated per pixel.
//
// Design decision (departs from the thesis): §3.3.1 forces a tile with fewer
// than two histogram peaks to background. That cuts off the end of a kernel
// poking into an otherwise empty tile (a 50-pixel end does not raise a peak
// above eta = 0.2 %, see detect_histogram_peaks). Here an empty tile instead
// takes its threshold from its non-empty neighbours: the Gaussian smoothing is
// a normalised convolution over the non-empty tiles only, so an empty tile's
// threshold is the Gaussian-weighted mean of the nearby Otsu thresholds (the
// same Gaussian over the whole grid when no non-empty tile is within the
// kernel). The empty-image guarantee of §3.3.1 is kept at frame level: when no
// tile of the frame holds foreground (foreground_threshold: two peaks, and a
// foreground class clear of the background noise), any_foreground is false
// and the binary is all background, so a frame with no kernel yields no
// object.
//
// Tiles: tile i of n along an axis of L pixels spans [tile_edge(L, n, i),
// tile_edge(L, n, i + 1)), i.e. near-equal tiles whose sizes differ by at most
// one pixel. A frame narrower (shorter) than tiles_x (tiles_y) gets one tile
// per column (row), so no tile is ever empty of pixels.
//
// Per-pixel threshold: bilinear interpolation between tile centres (the centre
// of a tile's pixel centres, exact for unequal tiles), clamped to the nearest
// centre outside them; a pixel is foreground where it is above the threshold.
#pragma once

#include <opencv2/core.hpp>

#include "tile_histograms.h"  // tile_edge

namespace rice {

struct SmoothHybridHistParams {
  int tiles_x = 8;              // §3.3.3: 8x8 tiles on 1360x1024
  int tiles_y = 8;
  double peak_eta = 0.002;      // §3.3.1: eta = 0.2 % of a tile's pixels
  int smooth_kernel = 7;        // §3.3.3: 7x7 Gaussian, here over the tile grid
  // sigma of the Gaussian over the tile grid, in tiles. The thesis's "7 x 7,
  // sigma = 2" (§3.3.3) does not say whether it runs over the grid of tile
  // thresholds or over the per-pixel threshold image; over the grid, sigma = 2
  // spreads the thresholds of a few tiles across half of an 8 x 8 grid and a
  // corner kernel gets the centre's threshold. 0.5 keeps each tile's own
  // threshold with a little of its neighbours' (measured: docs/segmentation.md,
  // "How far to smooth").
  double smooth_sigma = 0.5;
};

// The threshold of every tile, before and after smoothing. The grid is
// tile_grid_size(frame, params): tiles_y x tiles_x unless the frame is smaller.
struct TileThresholds {
  cv::Mat otsu;          // CV_32F tiles_y x tiles_x; Otsu threshold, NaN for an empty tile
  cv::Mat has_foreground;// CV_8U tiles_y x tiles_x; 1 where foreground_threshold found foreground
  cv::Mat smoothed;      // CV_32F tiles_y x tiles_x; after the Gaussian (all NaN when !any_foreground)
  bool any_foreground = false;  // false: the frame is empty and yields no object
};

// The tile grid used for a frame: (min(tiles_x, width), min(tiles_y, height)).
// Throws std::invalid_argument for invalid parameters.
cv::Size tile_grid_size(cv::Size frame, const SmoothHybridHistParams& params);

// Computes the tile thresholds of an 8-bit frame (any row stride). Throws
// std::invalid_argument for an empty or non-CV_8UC1 frame or invalid parameters.
TileThresholds compute_tile_thresholds(const cv::Mat& gray,
                                       const SmoothHybridHistParams& params);

// Writes the binary foreground (255) / background (0) image of gray using the
// per-pixel bilinear interpolation of the smoothed tile thresholds; binary is
// (re)allocated as CV_8UC1 of gray's size if it is not already. All zero when
// !thresholds.any_foreground. Throws std::invalid_argument for an invalid gray
// or a threshold grid that does not fit it.
void apply_tile_thresholds(const cv::Mat& gray, const TileThresholds& thresholds,
                           cv::Mat& binary);

// compute_tile_thresholds then apply_tile_thresholds.
void segment_smooth_hybrid_hist(const cv::Mat& gray, const SmoothHybridHistParams& params,
                                cv::Mat& binary);

}  // namespace rice
