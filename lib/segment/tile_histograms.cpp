#include "tile_histograms.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rice {

int tile_edge(int length, int tiles, int index) {
  return static_cast<int>(static_cast<int64_t>(index) * length / tiles);
}

std::vector<Histogram256> compute_tile_histograms(const cv::Mat& gray, cv::Size grid) {
  if (gray.empty()) throw std::invalid_argument("compute_tile_histograms: gray is empty");
  if (gray.type() != CV_8UC1) {
    throw std::invalid_argument("compute_tile_histograms: gray must be CV_8UC1 (8-bit, one channel)");
  }
  if (grid.width < 1 || grid.height < 1 || grid.width > gray.cols || grid.height > gray.rows) {
    throw std::invalid_argument("compute_tile_histograms: the grid must have 1.." + std::to_string(gray.cols) +
                                " x 1.." + std::to_string(gray.rows) + " tiles for this frame, got " +
                                std::to_string(grid.width) + " x " + std::to_string(grid.height));
  }
  const int tiles_x = grid.width;
  const int tiles_y = grid.height;

  // One pass over the frame, row by row through row pointers (gray may be a
  // strided view). Four interleaved partial histograms per tile break the
  // store-to-load dependency when neighbouring pixels share a grey level
  // (flat dark background), which otherwise dominates the cost. The partials
  // cover one row of tiles (32 KB for 8 tiles, cache-resident) and are merged
  // when the row of tiles is done.
  constexpr int kPartials = 4;
  std::vector<uint32_t> partial(static_cast<size_t>(tiles_x) * kPartials * 256);
  std::vector<Histogram256> histograms(static_cast<size_t>(tiles_x) * tiles_y);
  std::vector<int> col_start(tiles_x + 1);
  for (int t = 0; t <= tiles_x; ++t) col_start[t] = tile_edge(gray.cols, tiles_x, t);
  for (int tile_row = 0; tile_row < tiles_y; ++tile_row) {
    std::fill(partial.begin(), partial.end(), 0u);
    const int y0 = tile_edge(gray.rows, tiles_y, tile_row);
    const int y1 = tile_edge(gray.rows, tiles_y, tile_row + 1);
    for (int y = y0; y < y1; ++y) {
      const uint8_t* row = gray.ptr<uint8_t>(y);
      for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
        uint32_t* h0 = &partial[static_cast<size_t>(tile_col) * kPartials * 256];
        uint32_t* h1 = h0 + 256;
        uint32_t* h2 = h0 + 512;
        uint32_t* h3 = h0 + 768;
        int x = col_start[tile_col];
        const int x1 = col_start[tile_col + 1];
        for (; x + 4 <= x1; x += 4) {
          ++h0[row[x]];
          ++h1[row[x + 1]];
          ++h2[row[x + 2]];
          ++h3[row[x + 3]];
        }
        for (; x < x1; ++x) ++h0[row[x]];
      }
    }
    for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
      const uint32_t* h = &partial[static_cast<size_t>(tile_col) * kPartials * 256];
      Histogram256& histogram = histograms[static_cast<size_t>(tile_row) * tiles_x + tile_col];
      for (int i = 0; i < 256; ++i) histogram[i] = h[i] + h[i + 256] + h[i + 512] + h[i + 768];
    }
  }
  return histograms;
}

Histogram256 sum_histograms(const std::vector<Histogram256>& histograms) {
  Histogram256 total{};
  for (const Histogram256& h : histograms) {
    for (int i = 0; i < 256; ++i) total[i] += h[i];
  }
  return total;
}

bool any_tile_holds_foreground(const std::vector<Histogram256>& histograms, double eta) {
  detect_histogram_peaks(Histogram256{}, eta);  // validates eta even for an empty list
  for (const Histogram256& h : histograms) {
    if (foreground_threshold(h, eta) >= 0) return true;
  }
  return false;
}

}  // namespace rice
