#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "eval/eval_scenes.h"
#include "segment/segmenter.h"
#include "eval/segmentation_metrics.h"
#include "segment/smooth_hybrid_hist.h"
#include "sim/chute_sim.h"
#include "core/math_constants.h"

namespace {

using rice::apply_tile_thresholds;
using rice::compute_tile_thresholds;
using rice::segment_smooth_hybrid_hist;
using rice::SmoothHybridHistParams;
using rice::TileThresholds;

constexpr int kWidth = 1360;
constexpr int kHeight = 1024;
using rice::kPi;

// A kernel-like ellipse: centre, semi-axes (px) and the angle of the a axis
// from +x towards +y (degrees).
struct Ellipse {
  double cx, cy, a, b, angle_deg;
  double area() const { return kPi * a * b; }
  bool contains(double x, double y) const {
    const double c = std::cos(angle_deg * kPi / 180.0);
    const double s = std::sin(angle_deg * kPi / 180.0);
    const double u = ((x - cx) * c + (y - cy) * s) / a;
    const double v = (-(x - cx) * s + (y - cy) * c) / b;
    return u * u + v * v <= 1.0;
  }
  // Bounding box of the ellipse grown by `margin` pixels.
  cv::Rect box(int margin) const {
    const double r = a + margin;
    return cv::Rect(static_cast<int>(std::floor(cx - r)), static_cast<int>(std::floor(cy - r)),
                    static_cast<int>(2 * r + 2), static_cast<int>(2 * r + 2));
  }
};

// Rasterises ellipses by pixel-centre inclusion (their pixel count is within
// ~1 % of pi a b for kernel-sized ellipses; cv::ellipse FILLED adds ~5 %).
cv::Mat ellipse_mask(cv::Size size, const std::vector<Ellipse>& ellipses) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  for (const Ellipse& e : ellipses) {
    const cv::Rect box = e.box(1) & cv::Rect(0, 0, size.width, size.height);
    for (int y = box.y; y < box.y + box.height; ++y) {
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (e.contains(x, y)) mask.at<uint8_t>(y, x) = 255;
      }
    }
  }
  return mask;
}

struct Scene {
  double background_level = 14.0;  // grey levels at full light
  double kernel_level = 185.0;
  double falloff = 0.0;  // radial: the light at the corners is 1 - falloff of the centre's
  double ramp = 0.0;     // across: the light at the right edge is 1 - ramp of the left edge's
  double noise_sd = 2.0;
  uint64_t seed = 1;
};

// Background and kernels both scale with the light (the background is the
// strobe's stray light on the dark plate), which falls off quadratically with
// the radius from the centre and linearly from left to right.
cv::Mat render(cv::Size size, const std::vector<Ellipse>& ellipses, const Scene& scene) {
  const cv::Mat mask = ellipse_mask(size, ellipses);
  cv::Mat frame(size, CV_32F);
  const double cx = 0.5 * (size.width - 1);
  const double cy = 0.5 * (size.height - 1);
  const double r2_max = std::max(cx * cx + cy * cy, 1.0);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2_max;
      const double light = (1.0 - scene.falloff * r2) * (1.0 - scene.ramp * x / std::max(size.width - 1, 1));
      const double level = mask.at<uint8_t>(y, x) ? scene.kernel_level : scene.background_level;
      frame.at<float>(y, x) = static_cast<float>(level * light);
    }
  }
  if (scene.noise_sd > 0.0) {
    cv::Mat noise(size, CV_32F);
    cv::RNG rng(scene.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sd);
    frame += noise;
  }
  cv::Mat gray;
  frame.convertTo(gray, CV_8U);  // rounds and saturates
  return gray;
}

// A 6 x 5 lattice of kernels (6.6 x 2 mm at 12 px/mm) over the whole frame,
// various angles, none touching the border.
std::vector<Ellipse> kernel_lattice() {
  std::vector<Ellipse> ellipses;
  const double angles[] = {0, 30, 45, 60, 90, 120, 135, 150, 10, 75};
  int k = 0;
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 6; ++col) {
      const double x = 60 + col * (kWidth - 120) / 5.0;
      const double y = 60 + row * (kHeight - 120) / 4.0;
      ellipses.push_back({x, y, 39.6, 12.0, angles[k++ % 10]});
    }
  }
  return ellipses;
}

int count_in(const cv::Mat& binary, const cv::Rect& box) {
  return cv::countNonZero(binary(box & cv::Rect(0, 0, binary.cols, binary.rows)));
}

// ---- no kernel: the empty-frame guarantee ----

TEST(SmoothHybridHist, FrameWithoutKernelGivesAllZeroBinary) {
  for (double noise_sd : {1.0, 2.0, 4.0}) {
    Scene scene;
    scene.falloff = 0.3;
    scene.noise_sd = noise_sd;
    scene.seed = static_cast<uint64_t>(noise_sd * 10);
    const cv::Mat gray = render({kWidth, kHeight}, {}, scene);
    const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
    EXPECT_FALSE(thresholds.any_foreground) << "noise sd " << noise_sd;
    EXPECT_EQ(cv::countNonZero(thresholds.has_foreground), 0) << "noise sd " << noise_sd;
    cv::Mat binary;
    apply_tile_thresholds(gray, thresholds, binary);
    ASSERT_EQ(binary.size(), gray.size());
    ASSERT_EQ(binary.type(), CV_8UC1);
    EXPECT_EQ(cv::countNonZero(binary), 0) << "noise sd " << noise_sd;
  }
}

TEST(SmoothHybridHist, ConstantAndSaturatedFramesGiveAllZeroBinary) {
  for (int level : {0, 14, 128, 255}) {
    const cv::Mat gray(kHeight, kWidth, CV_8UC1, cv::Scalar(level));
    cv::Mat binary;
    segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
    EXPECT_EQ(cv::countNonZero(binary), 0) << "level " << level;
  }
}

TEST(SmoothHybridHist, EmptyTilesHaveNanOtsuAndNoForegroundFlag) {
  const cv::Mat gray(kHeight, kWidth, CV_8UC1, cv::Scalar(20));
  const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
  ASSERT_EQ(thresholds.otsu.size(), cv::Size(8, 8));
  ASSERT_EQ(thresholds.has_foreground.size(), cv::Size(8, 8));
  ASSERT_EQ(thresholds.smoothed.size(), cv::Size(8, 8));
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) {
      EXPECT_TRUE(std::isnan(thresholds.otsu.at<float>(r, c)));
      EXPECT_EQ(thresholds.has_foreground.at<uint8_t>(r, c), 0);
    }
  }
}

// ---- tiny frames ----

TEST(SmoothHybridHist, OneByOneFrameGivesOneTileAndNoForeground) {
  const cv::Mat gray(1, 1, CV_8UC1, cv::Scalar(200));
  const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
  EXPECT_EQ(thresholds.otsu.size(), cv::Size(1, 1));
  EXPECT_FALSE(thresholds.any_foreground);
  cv::Mat binary;
  apply_tile_thresholds(gray, thresholds, binary);
  ASSERT_EQ(binary.size(), cv::Size(1, 1));
  EXPECT_EQ(binary.at<uint8_t>(0, 0), 0);
}

// 7x5 frame: background around 10, a 3x3 bright square around 200, both with
// a little spread so each class makes a strict histogram peak.
cv::Mat small_frame() {
  cv::Mat gray(5, 7, CV_8UC1, cv::Scalar(10));
  gray.at<uint8_t>(0, 0) = 9;
  gray.at<uint8_t>(0, 6) = 11;
  gray.at<uint8_t>(4, 0) = 11;
  gray.at<uint8_t>(4, 6) = 9;
  gray(cv::Rect(2, 1, 3, 3)).setTo(200);
  gray.at<uint8_t>(1, 2) = 199;
  gray.at<uint8_t>(3, 4) = 201;
  return gray;
}

TEST(SmoothHybridHist, FrameSmallerThanTheTileGridGetsOnePixelTiles) {
  // 8x8 tiles on 7x5 pixels: one tile per pixel column and row. A one-pixel
  // tile has one occupied bin, so no tile can show two peaks: no foreground.
  const cv::Mat gray = small_frame();
  const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
  EXPECT_EQ(thresholds.otsu.size(), cv::Size(7, 5));
  EXPECT_EQ(rice::tile_grid_size(gray.size(), SmoothHybridHistParams{}), cv::Size(7, 5));
  EXPECT_FALSE(thresholds.any_foreground);
  cv::Mat binary;
  apply_tile_thresholds(gray, thresholds, binary);
  ASSERT_EQ(binary.size(), gray.size());
  EXPECT_EQ(cv::countNonZero(binary), 0);
}

TEST(SmoothHybridHist, SmallFrameWithOneTileSegmentsTheBrightSquare) {
  // One tile: peaks at 10 and 200; Otsu splits in the gap 11..198 -> 104.
  SmoothHybridHistParams params;
  params.tiles_x = 1;
  params.tiles_y = 1;
  const cv::Mat gray = small_frame();
  const TileThresholds thresholds = compute_tile_thresholds(gray, params);
  ASSERT_TRUE(thresholds.any_foreground);
  EXPECT_FLOAT_EQ(thresholds.otsu.at<float>(0, 0), 104.0f);
  EXPECT_FLOAT_EQ(thresholds.smoothed.at<float>(0, 0), 104.0f);
  cv::Mat binary;
  apply_tile_thresholds(gray, thresholds, binary);
  cv::Mat expected = cv::Mat::zeros(5, 7, CV_8UC1);
  expected(cv::Rect(2, 1, 3, 3)).setTo(255);
  EXPECT_EQ(cv::countNonZero(binary != expected), 0);
}

TEST(SmoothHybridHist, AssortedSmallFramesDoNotCrash) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(2, 1), cv::Size(1, 9), cv::Size(3, 2), cv::Size(9, 9),
                        cv::Size(17, 3), cv::Size(100, 1)}) {
    cv::Mat gray(size, CV_8UC1);
    cv::RNG rng(size.area());
    rng.fill(gray, cv::RNG::UNIFORM, 0, 256);
    cv::Mat binary;
    EXPECT_NO_THROW(segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary)) << size;
    EXPECT_EQ(binary.size(), size);
  }
}

// ---- thresholds: normalised convolution over non-empty tiles ----

// A 20x20 tile: background 9/10/11 (60/244/60 px) and a 6x6 block of the
// given level with 6 px at level-1 and 6 at level+1, so both classes make a
// strict peak. Otsu splits in the gap between 11 and level-1.
void fill_tile(cv::Mat tile, int level) {
  tile.setTo(10);
  tile.rowRange(0, 3).setTo(9);
  tile.rowRange(17, 20).setTo(11);
  if (level < 0) return;
  cv::Mat block = tile(cv::Rect(7, 7, 6, 6));
  block.setTo(level);
  block.row(0).setTo(level - 1);
  block.row(5).setTo(level + 1);
}

TEST(SmoothHybridHist, EmptyTileTakesTheGaussianMeanOfItsNonEmptyNeighbours) {
  // Three tiles in a row: Otsu 104 (block at 200: gap 11..198), empty, and 54
  // (block at 100: gap 11..98).
  cv::Mat gray(20, 60, CV_8UC1);
  fill_tile(gray(cv::Rect(0, 0, 20, 20)), 200);
  fill_tile(gray(cv::Rect(20, 0, 20, 20)), -1);
  fill_tile(gray(cv::Rect(40, 0, 20, 20)), 100);
  SmoothHybridHistParams params;
  params.tiles_x = 3;
  params.tiles_y = 1;
  params.smooth_sigma = 2.0;
  const TileThresholds t = compute_tile_thresholds(gray, params);
  ASSERT_TRUE(t.any_foreground);
  EXPECT_EQ(t.has_foreground.at<uint8_t>(0, 0), 1);
  EXPECT_EQ(t.has_foreground.at<uint8_t>(0, 1), 0);
  EXPECT_EQ(t.has_foreground.at<uint8_t>(0, 2), 1);
  EXPECT_FLOAT_EQ(t.otsu.at<float>(0, 0), 104.0f);
  EXPECT_TRUE(std::isnan(t.otsu.at<float>(0, 1)));
  EXPECT_FLOAT_EQ(t.otsu.at<float>(0, 2), 54.0f);
  // Weights exp(-d^2 / (2 sigma^2)), sigma = 2, over non-empty tiles only:
  // the middle tile sees both at d = 1 with equal weight.
  EXPECT_NEAR(t.smoothed.at<float>(0, 1), (104.0 + 54.0) / 2.0, 1e-4);
  // The outer tiles: own (d = 0, weight 1) and the other at d = 2 (weight e^-0.5).
  const double w2 = std::exp(-4.0 / 8.0);
  EXPECT_NEAR(t.smoothed.at<float>(0, 0), (104.0 + 54.0 * w2) / (1.0 + w2), 1e-4);
  EXPECT_NEAR(t.smoothed.at<float>(0, 2), (54.0 + 104.0 * w2) / (1.0 + w2), 1e-4);
}

TEST(SmoothHybridHist, EmptyTileBeyondTheKernelUsesTheWholeGridGaussian) {
  // Kernel 1x1 (no neighbours at all): the empty middle tile has no non-empty
  // tile in its window and falls back to the Gaussian over the whole grid.
  cv::Mat gray(20, 60, CV_8UC1);
  fill_tile(gray(cv::Rect(0, 0, 20, 20)), 200);
  fill_tile(gray(cv::Rect(20, 0, 20, 20)), -1);
  fill_tile(gray(cv::Rect(40, 0, 20, 20)), 100);
  SmoothHybridHistParams params;
  params.tiles_x = 3;
  params.tiles_y = 1;
  params.smooth_kernel = 1;
  const TileThresholds t = compute_tile_thresholds(gray, params);
  EXPECT_FLOAT_EQ(t.smoothed.at<float>(0, 0), 104.0f);
  EXPECT_FLOAT_EQ(t.smoothed.at<float>(0, 2), 54.0f);
  EXPECT_NEAR(t.smoothed.at<float>(0, 1), 79.0, 1e-4);
}

TEST(SmoothHybridHist, TinySigmaGivesTheNearestNonEmptyTilesThresholdNotNan) {
  // One non-empty tile in the corner of a 16 x 16 grid: at sigma = 0.05 every
  // weight exp(-d^2 / (2 sigma^2)) of the far tiles underflows to zero unless
  // the weights are taken relative to the nearest tile's.
  cv::Mat gray(320, 320, CV_8UC1);
  for (int r = 0; r < 16; ++r) {
    for (int c = 0; c < 16; ++c) fill_tile(gray(cv::Rect(20 * c, 20 * r, 20, 20)), r == 0 && c == 0 ? 200 : -1);
  }
  SmoothHybridHistParams params;
  params.tiles_x = 16;
  params.tiles_y = 16;
  params.smooth_sigma = 0.05;
  const TileThresholds t = compute_tile_thresholds(gray, params);
  ASSERT_TRUE(t.any_foreground);
  const float own = t.otsu.at<float>(0, 0);
  ASSERT_FALSE(std::isnan(own));
  for (int r = 0; r < 16; ++r) {
    for (int c = 0; c < 16; ++c) EXPECT_FLOAT_EQ(t.smoothed.at<float>(r, c), own) << r << "," << c;
  }
}

TEST(SmoothHybridHist, EqualTileThresholdsStayEqualAfterSmoothing) {
  // Normalised convolution of a constant is that constant, also at the grid border.
  cv::Mat gray(40, 60, CV_8UC1);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) fill_tile(gray(cv::Rect(20 * c, 20 * r, 20, 20)), 200);
  }
  SmoothHybridHistParams params;
  params.tiles_x = 3;
  params.tiles_y = 2;
  const TileThresholds t = compute_tile_thresholds(gray, params);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(t.smoothed.at<float>(r, c), 104.0f);
  }
}

// ---- per-pixel interpolation ----

TEST(SmoothHybridHist, PerPixelThresholdIsBilinearBetweenTileCentresAndClampedOutside) {
  // 41 x 20 pixels, 2 x 2 tiles: columns [0, 20) and [20, 41) (unequal), rows
  // [0, 10) and [10, 20). Tile centres: x = 9.5 and 30, y = 4.5 and 14.5.
  const cv::Size size(41, 20);
  TileThresholds t;
  t.any_foreground = true;
  t.smoothed = (cv::Mat_<float>(2, 2) << 100.0f, 200.0f, 150.0f, 50.0f);
  t.has_foreground = cv::Mat::ones(2, 2, CV_8U);
  t.otsu = t.smoothed.clone();
  const double cx[2] = {9.5, 30.0};
  const double cy[2] = {4.5, 14.5};
  const auto weight = [](double p, double c0, double c1) {
    return std::min(1.0, std::max(0.0, (p - c0) / (c1 - c0)));
  };
  // Every grey level at every pixel: gray(y, x) = level, one frame per level.
  int checked = 0;
  for (int level = 0; level < 256; level += 3) {
    const cv::Mat gray(size, CV_8UC1, cv::Scalar(level));
    cv::Mat binary;
    apply_tile_thresholds(gray, t, binary);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const double ax = weight(x, cx[0], cx[1]);
        const double ay = weight(y, cy[0], cy[1]);
        const double threshold = (1 - ay) * ((1 - ax) * 100 + ax * 200) + ay * ((1 - ax) * 150 + ax * 50);
        if (std::abs(threshold - std::round(threshold)) < 1e-3) continue;  // float rounding could go either way
        const bool foreground = level > threshold;
        ASSERT_EQ(binary.at<uint8_t>(y, x), foreground ? 255 : 0)
            << "x " << x << " y " << y << " level " << level << " threshold " << threshold;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 41 * 20 * 40);
}

// A straightforward reference of the per-pixel rule (smooth_hybrid_hist.h):
// in doubles, every pixel's bilinear threshold between tile centres, clamped
// outside them, and foreground where the grey level is above it. The fast
// path (fixed point, per-piece running sums) must agree at every pixel except
// where the threshold is within 1e-3 of the pixel's own whole grey level (there
// float rounding could go either way).
TEST(SmoothHybridHist, ApplyMatchesAStraightforwardReferenceOnSimulatorFrames) {
  struct Case {
    int width, height, tiles_x, tiles_y;
  };
  for (const Case c : {Case{1360, 1024, 8, 8}, Case{1361, 1023, 8, 8}, Case{333, 277, 13, 5}}) {
    rice::sim::SimParams sp;
    sp.width = c.width;
    sp.height = c.height;
    sp.illumination_gradient = 0.6;  // thresholds that vary across the frame
    rice::sim::ChuteSimulator sim(sp, 5);
    rice::SmoothHybridHistParams params;
    params.tiles_x = c.tiles_x;
    params.tiles_y = c.tiles_y;
    const cv::Mat gray = sim.next_frame().image;
    const TileThresholds t = rice::compute_tile_thresholds(gray, params);
    ASSERT_TRUE(t.any_foreground);
    cv::Mat binary;
    apply_tile_thresholds(gray, t, binary);
    const cv::Mat& grid = t.smoothed;
    const auto centres = [](int length, int tiles) {
      std::vector<double> centre(tiles);
      for (int i = 0; i < tiles; ++i)
        centre[i] = 0.5 * (rice::tile_edge(length, tiles, i) + rice::tile_edge(length, tiles, i + 1) - 1);
      return centre;
    };
    const std::vector<double> cx = centres(gray.cols, grid.cols), cy = centres(gray.rows, grid.rows);
    // Lower centre index and weight along one axis, clamped outside the centres.
    const auto locate = [](const std::vector<double>& centre, double p, int& lower, double& weight) {
      lower = 0;
      while (lower + 1 < static_cast<int>(centre.size()) && p >= centre[lower + 1]) ++lower;
      weight = lower + 1 < static_cast<int>(centre.size()) && p > centre[lower]
                   ? (p - centre[lower]) / (centre[lower + 1] - centre[lower])
                   : 0.0;
    };
    long long compared = 0, skipped = 0;
    for (int y = 0; y < gray.rows; ++y) {
      int r = 0;
      double wy = 0.0;
      locate(cy, y, r, wy);
      const int r1 = std::min(r + 1, grid.rows - 1);
      for (int x = 0; x < gray.cols; ++x) {
        int col = 0;
        double wx = 0.0;
        locate(cx, x, col, wx);
        const int c1 = std::min(col + 1, grid.cols - 1);
        const double top = (1 - wx) * grid.at<float>(r, col) + wx * grid.at<float>(r, c1);
        const double bottom = (1 - wx) * grid.at<float>(r1, col) + wx * grid.at<float>(r1, c1);
        const double threshold = (1 - wy) * top + wy * bottom;
        if (std::abs(threshold - std::round(threshold)) < 1e-3 && gray.at<uint8_t>(y, x) == std::round(threshold)) {
          ++skipped;
          continue;
        }
        ASSERT_EQ(binary.at<uint8_t>(y, x), gray.at<uint8_t>(y, x) > threshold ? 255 : 0)
            << c.width << "x" << c.height << " at x " << x << " y " << y << " threshold " << threshold;
        ++compared;
      }
    }
    EXPECT_LT(skipped, compared / 100) << "too few pixels compared";
  }
}

// ---- illumination gradient: the reason for tiles ----

TEST(SmoothHybridHist, SegmentsEveryKernelUnderStrongIlluminationFalloffWhereGlobalOtsuFails) {
  // Radial fall-off to 70 % at the corners and a ramp to 40 % at the right
  // edge: on the left the stray-light background is ~55 and the kernels ~200,
  // at the bottom right the background is ~17 and the kernels ~62. No single
  // grey level separates both ends; tile thresholds follow the light.
  Scene scene;
  scene.background_level = 60.0;
  scene.kernel_level = 220.0;
  scene.falloff = 0.3;
  scene.ramp = 0.6;
  scene.seed = 7;
  const std::vector<Ellipse> kernels = kernel_lattice();
  const cv::Mat gray = render({kWidth, kHeight}, kernels, scene);

  cv::Mat binary;
  segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
  cv::Mat global;
  cv::threshold(gray, global, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);

  int inside_boxes = 0;
  int global_failures = 0;
  for (const Ellipse& e : kernels) {
    const int area = count_in(binary, e.box(6));
    inside_boxes += area;
    EXPECT_NEAR(area, e.area(), 0.03 * e.area()) << "kernel at " << e.cx << ", " << e.cy;
    if (count_in(global, e.box(6)) < 0.9 * e.area()) ++global_failures;
  }
  EXPECT_EQ(cv::countNonZero(binary), inside_boxes) << "foreground outside every kernel";
  // The dim kernels on the right are lost or shrunk by one global threshold.
  EXPECT_GE(global_failures, 5);
}

TEST(SmoothHybridHist, KernelCrossingTileBordersIsNotCut) {
  // Tile borders at x = 170 k, y = 128 k. Kernels centred on tile corners and
  // edges, under a gradient, so neighbouring tiles have different thresholds.
  Scene scene;
  scene.falloff = 0.6;
  scene.seed = 11;
  std::vector<Ellipse> kernels = {
      {340, 256, 39.6, 12.0, 0}, {680, 512, 39.6, 12.0, 90}, {1020, 768, 39.6, 12.0, 45},
      {170, 640, 39.6, 12.0, 20}, {1190, 384, 39.6, 12.0, 135}, {850, 128, 39.6, 12.0, 0},
  };
  const cv::Mat gray = render({kWidth, kHeight}, kernels, scene);
  cv::Mat binary;
  segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
  for (const Ellipse& e : kernels) {
    const cv::Rect box = e.box(6);
    EXPECT_NEAR(count_in(binary, box), e.area(), 0.03 * e.area()) << "kernel at " << e.cx << ", " << e.cy;
    cv::Mat labels;
    const int labels_count = cv::connectedComponents(binary(box), labels, 8);
    EXPECT_EQ(labels_count, 2) << "kernel at " << e.cx << ", " << e.cy << " is in pieces";
  }
}

TEST(SmoothHybridHist, KernelEndInAnOtherwiseEmptyTileIsKept) {
  // A horizontal kernel in tile (row 3, col 2) whose tip pokes 7 px across
  // x = 510 into tile (3, 3). The tip is a cap of ~65 px, below the 131 px a
  // tile needs for a peak (3 * 0.002 * 21,760), so tile (3, 3) is empty. The
  // thesis would force it to background and cut the tip; here it borrows the
  // threshold of its neighbour.
  const Ellipse kernel{510.0 - 39.6 + 7.0, 448.0, 39.6, 12.0, 0.0};
  const cv::Mat gray = render({kWidth, kHeight}, {kernel}, Scene{});
  const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
  ASSERT_EQ(thresholds.has_foreground.at<uint8_t>(3, 2), 1);
  ASSERT_EQ(thresholds.has_foreground.at<uint8_t>(3, 3), 0) << "the test needs the tip's tile to be empty";
  cv::Mat binary;
  apply_tile_thresholds(gray, thresholds, binary);
  const cv::Mat truth = ellipse_mask(gray.size(), {kernel});
  const cv::Rect tip_tile(510, 384, 170, 128);
  const int tip_pixels = cv::countNonZero(truth(tip_tile));
  ASSERT_GT(tip_pixels, 40);
  EXPECT_EQ(cv::countNonZero(binary(tip_tile)), tip_pixels);
  EXPECT_EQ(cv::countNonZero(binary != truth), 0);
}

TEST(SmoothHybridHist, Fig315FragmentOnTheCornerOfFourEmptyTilesIsKeptWhenOtherKernelsAreInView) {
  // A ~50 px fragment centred on the corner of tiles (4, 4), (4, 5), (5, 4),
  // (5, 5): each gets ~12 px and is empty by the peak detector, yet they
  // borrow the thresholds of tiles holding kernels, so the fragment is kept.
  const Ellipse fragment{849.5, 639.5, 5.0, 3.2, 0.0};
  std::vector<Ellipse> kernels = {fragment, {600, 450, 39.6, 12.0, 30}, {1100, 830, 39.6, 12.0, 100}};
  const cv::Mat gray = render({kWidth, kHeight}, kernels, Scene{});
  const TileThresholds thresholds = compute_tile_thresholds(gray, SmoothHybridHistParams{});
  for (int r : {4, 5}) {
    for (int c : {4, 5}) EXPECT_EQ(thresholds.has_foreground.at<uint8_t>(r, c), 0);
  }
  cv::Mat binary;
  apply_tile_thresholds(gray, thresholds, binary);
  const cv::Mat truth = ellipse_mask(gray.size(), kernels);
  EXPECT_EQ(cv::countNonZero(binary != truth), 0);
  EXPECT_NEAR(count_in(binary, fragment.box(3)), fragment.area(), 0.15 * fragment.area());
}

TEST(SmoothHybridHist, FragmentAloneInTheFrameIsLostByTheEmptyFrameGuarantee) {
  // The documented limit: when no tile has two peaks the frame is empty.
  const Ellipse fragment{849.5, 639.5, 5.0, 3.2, 0.0};
  const cv::Mat gray = render({kWidth, kHeight}, {fragment}, Scene{});
  cv::Mat binary;
  segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary), 0);
}

TEST(SmoothHybridHist, NoiseFreeFrameIsSegmentedExactly) {
  // Background exactly 14, kernels exactly 185: every histogram is two
  // one-bin spikes, which the peak detector must still see as two peaks.
  Scene scene;
  scene.noise_sd = 0.0;
  const std::vector<Ellipse> kernels = kernel_lattice();
  const cv::Mat gray = render({kWidth, kHeight}, kernels, scene);
  cv::Mat binary;
  segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
  EXPECT_EQ(cv::countNonZero(binary != ellipse_mask(gray.size(), kernels)), 0);
}

// ---- strides ----

TEST(SmoothHybridHist, Width1361WithPaddedStrideMatchesAContinuousCopy) {
  const cv::Size size(1361, kHeight);
  Scene scene;
  scene.falloff = 0.5;
  std::vector<Ellipse> kernels = kernel_lattice();
  const cv::Mat frame = render(size, kernels, scene);
  // The same pixels in a buffer whose rows are padded to 1364 bytes, the
  // padding bright so reading it would show.
  const size_t stride = 1364;
  std::vector<uint8_t> buffer(stride * size.height, 255);
  cv::Mat strided(size, CV_8UC1, buffer.data(), stride);
  frame.copyTo(strided);
  ASSERT_FALSE(strided.isContinuous());

  cv::Mat from_strided;
  cv::Mat from_continuous;
  segment_smooth_hybrid_hist(strided, SmoothHybridHistParams{}, from_strided);
  segment_smooth_hybrid_hist(frame.clone(), SmoothHybridHistParams{}, from_continuous);
  ASSERT_EQ(from_strided.size(), size);
  EXPECT_GT(cv::countNonZero(from_continuous), 0);
  EXPECT_EQ(cv::countNonZero(from_strided != from_continuous), 0);
}

TEST(SmoothHybridHist, RoiViewMatchesAContinuousCopy) {
  Scene scene;
  scene.falloff = 0.5;
  scene.seed = 3;
  const cv::Mat big = render({1500, 1200}, kernel_lattice(), scene);
  const cv::Mat view = big(cv::Rect(37, 51, kWidth, kHeight));
  ASSERT_FALSE(view.isContinuous());
  cv::Mat from_view;
  cv::Mat from_copy;
  segment_smooth_hybrid_hist(view, SmoothHybridHistParams{}, from_view);
  segment_smooth_hybrid_hist(view.clone(), SmoothHybridHistParams{}, from_copy);
  EXPECT_GT(cv::countNonZero(from_copy), 0);
  EXPECT_EQ(cv::countNonZero(from_view != from_copy), 0);
}

TEST(SmoothHybridHist, WritesIntoAPreallocatedBinaryOfTheRightSize) {
  const cv::Mat gray = render({kWidth, kHeight}, kernel_lattice(), Scene{});
  cv::Mat binary(gray.size(), CV_8UC1, cv::Scalar(77));
  const uint8_t* data = binary.data;
  segment_smooth_hybrid_hist(gray, SmoothHybridHistParams{}, binary);
  EXPECT_EQ(binary.data, data);
  EXPECT_EQ(cv::countNonZero((binary != 0) & (binary != 255)), 0);
}

// ---- validation ----

void expect_invalid(const SmoothHybridHistParams& params, const std::string& name) {
  const cv::Mat gray(64, 64, CV_8UC1, cv::Scalar(10));
  try {
    compute_tile_thresholds(gray, params);
    ADD_FAILURE() << "expected std::invalid_argument for " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(SmoothHybridHist, RejectsInvalidParametersNamingThem) {
  SmoothHybridHistParams p;
  p.tiles_x = 0;
  expect_invalid(p, "tiles_x");
  p = {};
  p.tiles_y = -1;
  expect_invalid(p, "tiles_y");
  p = {};
  p.peak_eta = 1.5;
  expect_invalid(p, "peak_eta");
  p = {};
  p.smooth_kernel = 6;
  expect_invalid(p, "smooth_kernel");
  p = {};
  p.smooth_sigma = 0.0;
  expect_invalid(p, "smooth_sigma");
}

TEST(SmoothHybridHist, RejectsEmptyOrNonGrayFrames) {
  cv::Mat binary;
  EXPECT_THROW(segment_smooth_hybrid_hist(cv::Mat(), SmoothHybridHistParams{}, binary), std::invalid_argument);
  EXPECT_THROW(segment_smooth_hybrid_hist(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), SmoothHybridHistParams{},
                                          binary),
               std::invalid_argument);
  EXPECT_THROW(segment_smooth_hybrid_hist(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), SmoothHybridHistParams{},
                                          binary),
               std::invalid_argument);
}

// ---- the default sigma, on a field of kernels (docs/segmentation.md, "How far to smooth") ----

// The formation of nine eval kernels at twelve places of one frame (a 4 x 3
// grid, as rice-eval segment's full field), rim 235, fall-off F.
rice::EvalScene full_field(double falloff) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 1);
  rice::EvalSceneSpec spec;
  spec.illumination_falloff = falloff;
  spec.spacing_px = 110.0;
  for (double y : {166.0, 512.0, 858.0}) {
    for (double x : {166.0, 509.0, 851.0, 1194.0}) spec.formation_centres.emplace_back(x, y);
  }
  spec.noise_seed = 11;
  return rice::render_eval_scene(kernels, spec);
}

// Mean SEME over the scene's kernels of a binary (no post filters: the
// kernels are apart and the plate is clean).
double mean_edge_mismatch(const cv::Mat& binary, const rice::EvalScene& scene) {
  double sum = 0.0;
  for (const cv::Rect& roi : scene.kernel_rois)
    sum += rice::score_segmentation(binary, scene.truth_mask, roi).edge_mismatch;
  return sum / static_cast<double>(scene.kernel_rois.size());
}

// Kernels with at least 90 % of their truth pixels in the binary.
int kernels_held(const cv::Mat& binary, const rice::EvalScene& scene) {
  int held = 0;
  for (const cv::Rect& roi : scene.kernel_rois) {
    cv::Mat both;
    cv::bitwise_and(binary(roi), scene.truth_mask(roi), both);
    if (cv::countNonZero(both) >= 0.9 * cv::countNonZero(scene.truth_mask(roi))) ++held;
  }
  return held;
}

TEST(SmoothHybridHist, DefaultSigmaFollowsTheLightOfAFullFieldBetterThanSigmaTwoAndOneGlobalOtsu) {
  // Measured with rice-eval segment --sigma-sweep: SEME 0.041 at the default
  // sigma, 0.072 at sigma = 2 tiles (the thesis's figure read over the grid),
  // 0.096 for one global Otsu threshold, at F = 0.7.
  const rice::EvalScene scene = full_field(0.7);
  cv::Mat by_default, by_sigma2, global;
  segment_smooth_hybrid_hist(scene.image, SmoothHybridHistParams{}, by_default);
  SmoothHybridHistParams sigma2;
  sigma2.smooth_sigma = 2.0;
  segment_smooth_hybrid_hist(scene.image, sigma2, by_sigma2);
  rice::SegmentParams globalhist;
  globalhist.method = rice::SegmentMethod::globalhist;
  rice::segment_frame(scene.image, globalhist, global);
  const double seme_default = mean_edge_mismatch(by_default, scene);
  EXPECT_LT(seme_default, 0.8 * mean_edge_mismatch(by_sigma2, scene));
  EXPECT_LT(seme_default, 0.6 * mean_edge_mismatch(global, scene));
  EXPECT_LT(seme_default, 0.06);
}

TEST(SmoothHybridHist, DefaultKeepsEveryKernelOfAFullFieldWhereTheCornersGetATenthOfTheLight) {
  // F = 0.9: the corner kernels are lit at a tenth of the centre's light.
  const rice::EvalScene scene = full_field(0.9);
  cv::Mat binary, global;
  segment_smooth_hybrid_hist(scene.image, SmoothHybridHistParams{}, binary);
  rice::SegmentParams globalhist;
  globalhist.method = rice::SegmentMethod::globalhist;
  rice::segment_frame(scene.image, globalhist, global);
  EXPECT_EQ(kernels_held(binary, scene), static_cast<int>(scene.kernel_rois.size()));
  EXPECT_LT(kernels_held(global, scene), static_cast<int>(scene.kernel_rois.size()));
}

}  // namespace
