#include "sim/target_render.h"

#include <gtest/gtest.h>

namespace {

rice::sim::TargetRenderParams small() {
  rice::sim::TargetRenderParams p;
  p.width = 240; // 20 mm at 12 px/mm: dot centres every 2 mm
  p.height = 120;
  p.noise = 0;
  p.illumination_gradient = 0;
  return p;
}

TEST(TargetRender, DotsOnTheLatticeWithoutLens) {
  const auto t = rice::sim::render_target(small(), 1);
  ASSERT_EQ(t.image.type(), CV_8UC1);
  int complete = 0;
  for (const auto &d : t.dots) {
    EXPECT_NEAR(d.plane_mm.x, 2.0 * d.lattice.x, 1e-9);
    EXPECT_NEAR(d.image_px.x, 119.5 + 12.0 * d.plane_mm.x, 1e-9);
    complete += d.complete;
  }
  // The view spans x in [-9.96, 10.04] mm and y in [-4.96, 5.04] mm around the
  // centre pixel (119.5, 59.5); a whole 1 mm dot needs its centre 0.5 mm (and
  // the 1 px margin) inside: x = -8..8 (9 columns), y = -4..4 (5 rows).
  EXPECT_EQ(complete, 45);
  // A dot's centre is dark, the space between dots white.
  EXPECT_LT(t.image.at<uint8_t>(60, 120 - 1),
            60); // pixel (119, 60) ~ centre (119.5, 59.5)
  EXPECT_GT(t.image.at<uint8_t>(60 - 12, 120 - 12), 200);
}

TEST(TargetRender, DarkAreaIsTheDotsArea) {
  auto p = small();
  p.background_level = 200;
  p.dot_level = 0;
  const auto t = rice::sim::render_target(p, 1);
  // Darkness of one complete dot = pi r^2 px^2 at 12 px/mm: pi * 36 px.
  const cv::Rect one(120 - 12, 60 - 12, 24,
                     24); // the dot at (0.5 px off) the centre, mostly
  double dark = 0;
  for (int y = one.y; y < one.y + one.height; ++y)
    for (int x = one.x; x < one.x + one.width; ++x)
      dark += (200.0 - t.image.at<uint8_t>(y, x)) / 200.0;
  EXPECT_NEAR(dark, 3.14159265 * 36.0, 0.03 * 3.14159265 * 36.0);
}

TEST(TargetRender, MissingDotsAndSixteenBits) {
  auto p = small();
  const size_t all = rice::sim::render_target(p, 1).dots.size();
  p.missing_dots = 3;
  p.missing = {{0, 0}};
  p.bit_depth = 16;
  const auto t = rice::sim::render_target(p, 1);
  EXPECT_EQ(t.dots.size(), all - 4);
  EXPECT_EQ(t.image.type(), CV_16UC1);
  for (const auto &d : t.dots)
    EXPECT_FALSE(d.lattice == cv::Point2i(0, 0));
  EXPECT_GT(t.image.at<uint16_t>(60, 119),
            200 * 256); // no dot at the centre now
}

TEST(TargetRender, LensMovesTheDotsAsTheModelSays) {
  auto p = small();
  p.lens = rice::sim::lens_preset("8mm");
  p.lens.focal_px = 400;
  p.rotation_deg = 30;
  const auto t = rice::sim::render_target(p, 1);
  const rice::sim::LensModel lens(p.lens, cv::Size(p.width, p.height));
  ASSERT_FALSE(t.dots.empty());
  for (const auto &d : t.dots) {
    const cv::Point2d e = lens.to_px(d.plane_mm) - d.image_px;
    EXPECT_LT(std::hypot(e.x, e.y), 1e-9);
  }
}

TEST(TargetRender, RejectsBadParameters) {
  auto p = small();
  p.dot_diameter_mm = 2.5;
  EXPECT_THROW(rice::sim::render_target(p, 1), std::invalid_argument);
  p = small();
  p.bit_depth = 12;
  EXPECT_THROW(rice::sim::render_target(p, 1), std::invalid_argument);
}

} // namespace
