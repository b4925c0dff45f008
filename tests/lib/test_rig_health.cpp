// RigHealth on drawn frames: kernels as bright rectangles on a dark
// background, whose light, count and touching status the test sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "health/rig_health.h"

namespace {

struct Scene {
  cv::Mat gray;
  std::vector<rice::HealthObject> objects;
};

// n kernels of 20 x 8 px at `level` on a background of 14, at places that move every frame; `touching`
// of them marked touching.
Scene scene(uint64_t frame, int n, int touching, double level) {
  Scene s;
  s.gray = cv::Mat(240, 320, CV_8UC1, cv::Scalar(14));
  for (int i = 0; i < n; ++i) {
    const cv::Rect box(10 + static_cast<int>((frame * 37 + i * 71) % 280), 10 + static_cast<int>((frame * 13 + i * 29) % 200), 20, 8);
    s.gray(box).setTo(level);
    rice::HealthObject o;
    o.status = i < touching ? rice::ObjectStatus::touching : rice::ObjectStatus::single;
    o.bbox = box;
    o.centroid_px = cv::Point2d(box.x + 10, box.y + 4);
    o.area_px = box.area();
    s.objects.push_back(o);
  }
  return s;
}

std::vector<std::string> codes(const rice::FrameHealth& h) {
  std::vector<std::string> c;
  for (const auto& w : h.warnings) c.push_back(w.code);
  return c;
}

}  // namespace

TEST(RigHealth, LightDriftAgainstTheStartAndTheHoldBeforeItEnds) {
  rice::RigHealthParams p;
  p.brightness = {10.0, 50};
  p.background = {10.0, 5};
  p.hold_frames = 5;
  rice::RigHealth health(p);
  uint64_t f = 0;
  rice::FrameHealth h;
  for (; f < 50; ++f) h = health.update({scene(f, 5, 0, 180).gray, scene(f, 5, 0, 180).objects, f});
  EXPECT_DOUBLE_EQ(h.kernel_brightness_reference, 180.0);
  EXPECT_DOUBLE_EQ(h.background_level, 14.0);
  EXPECT_TRUE(h.warnings.empty());
  // 140 / 180 = 0.78: beyond 15 % once the smoothed value passes 153, i.e.
  // 180 - 40 (1 - 0.9^k) < 153 after k = 11 kernels, the third frame of 5.
  uint64_t started = 0;
  for (; f < 80; ++f) {
    const Scene s = scene(f, 5, 0, 140);
    h = health.update({s.gray, s.objects, f});
    if (!started && codes(h) == std::vector<std::string>{"light_drift"}) started = f;
  }
  EXPECT_EQ(started, 52u);
  // Back to 180 at frame 80: the smoothed value is within 15 % after 4 kernels
  // (180 - 40 * 0.9^k > 153), so frame 79 is the last one on; the code holds
  // until 79 + hold_frames = 84.
  uint64_t ended = 0;
  for (; f < 120 && !ended; ++f) {
    const Scene s = scene(f, 5, 0, 180);
    h = health.update({s.gray, s.objects, f});
    if (h.warnings.empty()) ended = f;
  }
  EXPECT_EQ(ended, 84u);
}

TEST(RigHealth, FeedDenseAndNoKernels) {
  rice::RigHealthParams p;
  p.no_kernels_frames = 10;
  rice::RigHealth health(p);
  rice::FrameHealth h;
  uint64_t f = 0;
  for (; f < 100; ++f) h = health.update({scene(f, 6, 3, 180).gray, scene(f, 6, 3, 180).objects, f});
  EXPECT_DOUBLE_EQ(h.touching_share, 0.5);
  EXPECT_EQ(codes(h), std::vector<std::string>{"feed_dense"});
  // No kernels: no_kernels from the 10th empty frame on (feed_dense holds a while, then goes).
  for (uint64_t k = 1; k <= 60; ++k, ++f) {
    h = health.update({cv::Mat(240, 320, CV_8UC1, cv::Scalar(14)), {}, f});
    const std::vector<std::string> c = codes(h);
    const bool on = std::find(c.begin(), c.end(), "no_kernels") != c.end();
    EXPECT_EQ(on, k >= 10) << "empty frame " << k;
  }
  EXPECT_EQ(codes(h), std::vector<std::string>{"no_kernels"});
}

TEST(RigHealth, FrameDropsFromTheCounterAndTheCameraFrameNumber) {
  rice::RigHealthParams p;
  p.gaps.window_frames = 20;
  p.hold_frames = 1;
  rice::RigHealth health(p);
  rice::FrameHealth h;
  for (int64_t c = 0; c < 30; ++c) h = health.update({scene(c, 4, 0, 180).gray, scene(c, 4, 0, 180).objects, (uint64_t)c, c});
  EXPECT_TRUE(h.warnings.empty());
  h = health.update({scene(31, 4, 0, 180).gray, scene(31, 4, 0, 180).objects, 30, 32});  // 30 and 31 lost
  EXPECT_EQ(h.frame, 32u);
  EXPECT_EQ(h.dropped_frames, 2u);
  EXPECT_EQ(codes(h), std::vector<std::string>{"frame_drops"});
}

TEST(RigHealth, RefusesBadThresholds) {
  rice::RigHealthParams p;
  p.max_edge_width_ratio = 0.9;
  EXPECT_THROW(rice::RigHealth{p}, std::invalid_argument);
}
