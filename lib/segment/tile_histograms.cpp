#include "tile_histograms.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rice {

int tile_edge(int length, int tiles, int index) {
  return static_cast<int>(static_cast<int64_t>(index) * length / tiles);
}

namespace {

// One pass over the frame, row by row through row pointers (gray may be a
// strided view). Interleaved partial histograms per tile break the
// store-to-load dependency when neighbouring pixels share a grey level (flat
// dark background), which otherwise dominates the cost. The partials cover
// one row of tiles and are merged when the row of tiles is done; in 16-bit
// counts (eight of them per tile, 32 KB for 8 tiles: cache-resident) where no
// partial can count past 65,535, else in 32-bit ones.
template <typename Count, int kPartials>
void count_tiles(const cv::Mat& gray, int tiles_x, int tiles_y, std::vector<Histogram256>& histograms) {
  std::vector<Count> partial(static_cast<size_t>(tiles_x) * kPartials * 256);
  std::vector<int> col_start(tiles_x + 1);
  for (int t = 0; t <= tiles_x; ++t) col_start[t] = tile_edge(gray.cols, tiles_x, t);
  for (int tile_row = 0; tile_row < tiles_y; ++tile_row) {
    std::fill(partial.begin(), partial.end(), Count{0});
    const int y0 = tile_edge(gray.rows, tiles_y, tile_row);
    const int y1 = tile_edge(gray.rows, tiles_y, tile_row + 1);
    for (int y = y0; y < y1; ++y) {
      const uint8_t* row = gray.ptr<uint8_t>(y);
      for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
        Count* h = &partial[static_cast<size_t>(tile_col) * kPartials * 256];
        int x = col_start[tile_col];
        const int x1 = col_start[tile_col + 1];
        for (; x + kPartials <= x1; x += kPartials)
          for (int k = 0; k < kPartials; ++k) ++h[k * 256 + row[x + k]];
        for (; x < x1; ++x) ++h[row[x]];
      }
    }
    for (int tile_col = 0; tile_col < tiles_x; ++tile_col) {
      const Count* h = &partial[static_cast<size_t>(tile_col) * kPartials * 256];
      Histogram256& histogram = histograms[static_cast<size_t>(tile_row) * tiles_x + tile_col];
      for (int i = 0; i < 256; ++i) {
        uint32_t sum = 0;
        for (int k = 0; k < kPartials; ++k) sum += h[k * 256 + i];
        histogram[i] = sum;
      }
    }
  }
}

}  // namespace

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
  std::vector<Histogram256> histograms(static_cast<size_t>(grid.width) * grid.height);
  // The largest tile (edges at i * length / tiles) spans at most ceil(length / tiles) pixels each way; a
  // partial counts at most every eighth pixel of a tile's row plus the row's last seven (the first partial).
  const int64_t tile_w = (gray.cols + grid.width - 1) / grid.width;
  const int64_t tile_h = (gray.rows + grid.height - 1) / grid.height;
  if ((tile_w / 8 + 7) * tile_h <= UINT16_MAX)
    count_tiles<uint16_t, 8>(gray, grid.width, grid.height, histograms);
  else
    count_tiles<uint32_t, 4>(gray, grid.width, grid.height, histograms);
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
