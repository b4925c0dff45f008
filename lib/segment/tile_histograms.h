// The tile grid of the tiled methods (§3.3.1, §3.3.3) and one histogram per
// tile, made in one pass over the frame.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "histogram.h"

namespace rice {

// First pixel of tile `index` (0..tiles) along an axis of `length` pixels cut
// into `tiles` near-equal tiles: floor(index * length / tiles). Tile i spans
// [tile_edge(L, n, i), tile_edge(L, n, i + 1)); sizes differ by at most one.
int tile_edge(int length, int tiles, int index);

// The 256-bin histogram of every tile of an 8-bit frame (any row stride) cut
// into grid.width x grid.height tiles, row-major (tile (row, col) at
// row * grid.width + col). Throws std::invalid_argument for an empty or
// non-CV_8UC1 frame, or a grid that is not 1..width x 1..height.
std::vector<Histogram256> compute_tile_histograms(const cv::Mat& gray, cv::Size grid);

// The sum of the tile histograms: the histogram of the whole frame.
Histogram256 sum_histograms(const std::vector<Histogram256>& histograms);

// Frame-level empty-image test of §3.3.1: true when at least one tile's
// histogram holds foreground by foreground_threshold(eta) (two peaks by
// detect_histogram_peaks, and a foreground class that stands clear of the
// background noise). The whole-frame
// histogram is no substitute: at eta = 0.2 % a 1360x1024 frame needs more than
// 3 * eta * N = 8,356 kernel pixels (about ten kernels) before it shows a
// peak, while one kernel in a 170x128 tile makes one.
bool any_tile_holds_foreground(const std::vector<Histogram256>& histograms, double eta);

}  // namespace rice
