#include <gtest/gtest.h>

#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "segment/tile_histograms.h"

namespace {

using rice::compute_tile_histograms;
using rice::Histogram256;

TEST(TileEdge, CutsAnAxisIntoNearEqualTiles) {
  // 10 px in 3 tiles: floor(10 i / 3) = 0, 3, 6, 10.
  EXPECT_EQ(rice::tile_edge(10, 3, 0), 0);
  EXPECT_EQ(rice::tile_edge(10, 3, 1), 3);
  EXPECT_EQ(rice::tile_edge(10, 3, 2), 6);
  EXPECT_EQ(rice::tile_edge(10, 3, 3), 10);
}

TEST(TileHistograms, CountEachTilesPixelsByGreyLevel) {
  // 4x2 frame, 2x1 tiles: left tile holds levels 1,2,1,2, right tile 7,7,7,9.
  const cv::Mat gray = (cv::Mat_<uint8_t>(2, 4) << 1, 2, 7, 7, 1, 2, 7, 9);
  const auto h = compute_tile_histograms(gray, cv::Size(2, 1));
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0][1], 2u);
  EXPECT_EQ(h[0][2], 2u);
  EXPECT_EQ(std::accumulate(h[0].begin(), h[0].end(), 0u), 4u);
  EXPECT_EQ(h[1][7], 3u);
  EXPECT_EQ(h[1][9], 1u);
  const Histogram256 total = rice::sum_histograms(h);
  EXPECT_EQ(total[7], 3u);
  EXPECT_EQ(std::accumulate(total.begin(), total.end(), 0u), 8u);
}

TEST(TileHistograms, HonourTheStrideOfAView) {
  cv::Mat big(10, 10, CV_8UC1, cv::Scalar(200));
  big(cv::Rect(2, 2, 5, 3)).setTo(4);
  const auto h = compute_tile_histograms(big(cv::Rect(2, 2, 5, 3)), cv::Size(1, 1));
  EXPECT_EQ(h[0][4], 15u);
  EXPECT_EQ(h[0][200], 0u);
}

TEST(TileHistograms, LargeAndSmallTilesCountLikeAPixelByPixelTally) {
  // Random levels, several grids (16-bit counts for small tiles, 32-bit for
  // large ones): every tile equals a plain tally.
  cv::Mat gray(700, 610, CV_8UC1);
  cv::randu(gray, 0, 256);
  gray(cv::Rect(0, 0, 305, 350)).setTo(9);  // one level filling a 106,750-pixel tile of the 2x2 grid
  for (const cv::Size grid : {cv::Size(1, 1), cv::Size(2, 2), cv::Size(3, 7), cv::Size(8, 8), cv::Size(61, 70)}) {
    const auto h = compute_tile_histograms(gray, grid);
    ASSERT_EQ(h.size(), static_cast<size_t>(grid.area()));
    for (int ty = 0; ty < grid.height; ++ty)
      for (int tx = 0; tx < grid.width; ++tx) {
        Histogram256 tally{};
        for (int y = rice::tile_edge(gray.rows, grid.height, ty); y < rice::tile_edge(gray.rows, grid.height, ty + 1); ++y)
          for (int x = rice::tile_edge(gray.cols, grid.width, tx); x < rice::tile_edge(gray.cols, grid.width, tx + 1); ++x)
            ++tally[gray.at<uint8_t>(y, x)];
        EXPECT_EQ(h[static_cast<size_t>(ty * grid.width + tx)], tally) << grid << " tile " << tx << "," << ty;
      }
  }
  EXPECT_EQ(compute_tile_histograms(gray, cv::Size(2, 2))[0][9], 305u * 350u);
  // One level over a tile whose partial counts would pass 65,535 (100,000 each): 32-bit counts.
  const cv::Mat flat(800, 1000, CV_8UC1, cv::Scalar(77));
  EXPECT_EQ(compute_tile_histograms(flat, cv::Size(1, 1))[0][77], 800000u);
}

TEST(TileHistograms, RefuseBadInput) {
  EXPECT_THROW(compute_tile_histograms(cv::Mat(), cv::Size(1, 1)), std::invalid_argument);
  EXPECT_THROW(compute_tile_histograms(cv::Mat(4, 4, CV_16UC1), cv::Size(1, 1)), std::invalid_argument);
  EXPECT_THROW(compute_tile_histograms(cv::Mat(4, 4, CV_8UC1), cv::Size(5, 1)), std::invalid_argument);
  EXPECT_THROW(compute_tile_histograms(cv::Mat(4, 4, CV_8UC1), cv::Size(0, 1)), std::invalid_argument);
  EXPECT_THROW(rice::any_tile_holds_foreground({}, 1.5), std::invalid_argument);
}

TEST(AnyTileHasTwoPeaks, OneKernelInOneTileMakesTheFrameNonEmpty) {
  cv::Mat gray(1024, 1360, CV_8UC1);
  cv::randn(gray, 14, 2);
  const cv::Size grid(8, 8);
  EXPECT_FALSE(rice::any_tile_holds_foreground(compute_tile_histograms(gray, grid), 0.002));
  // One 80x24 kernel (about 1,500 px) in one 170x128 tile: 7 % of the tile,
  // but 0.1 % of the frame, below eta for the frame's own histogram.
  cv::ellipse(gray, cv::Point(85, 64), cv::Size(40, 12), 0, 0, 360, cv::Scalar(185), cv::FILLED);
  EXPECT_TRUE(rice::any_tile_holds_foreground(compute_tile_histograms(gray, grid), 0.002));
}

TEST(AnyTileHasTwoPeaks, ADustyPlateWithoutKernelsIsEmpty) {
  // A broad textured background (mean 24, sd 7, correlated): one peak with a
  // bumpy top, which the valley test keeps from counting as two.
  cv::Mat texture(1024, 1360, CV_32F);
  cv::randn(texture, 0, 1);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 2.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(texture, mean, sd);
  cv::Mat gray;
  texture.convertTo(gray, CV_8UC1, 7.0 / sd[0], 24.0 - 7.0 * mean[0] / sd[0]);
  EXPECT_FALSE(rice::any_tile_holds_foreground(compute_tile_histograms(gray, cv::Size(8, 8)), 0.002));
}

}  // namespace
