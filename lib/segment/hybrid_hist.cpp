#include "hybrid_hist.h"

#include <cstdint>

namespace rice {

void segment_hybrid_hist(const cv::Mat& gray, const SmoothHybridHistParams& params, cv::Mat& binary) {
  const TileThresholds thresholds = compute_tile_thresholds(gray, params);
  binary.create(gray.size(), CV_8UC1);
  const cv::Mat& grid = thresholds.otsu;
  for (int tile_row = 0; tile_row < grid.rows; ++tile_row) {
    const int y0 = tile_edge(gray.rows, grid.rows, tile_row);
    const int y1 = tile_edge(gray.rows, grid.rows, tile_row + 1);
    for (int tile_col = 0; tile_col < grid.cols; ++tile_col) {
      const int x0 = tile_edge(gray.cols, grid.cols, tile_col);
      const int x1 = tile_edge(gray.cols, grid.cols, tile_col + 1);
      const cv::Rect tile(x0, y0, x1 - x0, y1 - y0);
      cv::Mat out = binary(tile);
      if (!thresholds.has_foreground.at<uint8_t>(tile_row, tile_col)) {
        out.setTo(0);  // §3.3.1: an empty tile is forced to background
        continue;
      }
      cv::compare(gray(tile), static_cast<double>(grid.at<float>(tile_row, tile_col)), out, cv::CMP_GT);
    }
  }
}

}  // namespace rice
