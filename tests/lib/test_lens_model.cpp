#include "sim/lens_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(LensModel, NoneIsAUniformScaleAboutTheCentre) {
  const rice::sim::LensModel lens(rice::sim::lens_preset("none", 10.0),
                                  cv::Size(101, 51));
  EXPECT_TRUE(lens.is_identity());
  const cv::Point2d px = lens.to_px({2.0, -1.0});
  EXPECT_DOUBLE_EQ(px.x, 50.0 + 20.0);
  EXPECT_DOUBLE_EQ(px.y, 25.0 - 10.0);
  const cv::Point2d mm = lens.to_mm({70.0, 15.0});
  EXPECT_DOUBLE_EQ(mm.x, 2.0);
  EXPECT_DOUBLE_EQ(mm.y, -1.0);
}

TEST(LensModel, RadialDistortionOnTheAxisFollowsBrown) {
  rice::sim::LensParams p;
  p.pixels_per_mm = 10.0;
  p.focal_px = 1000.0; // working distance 100 mm
  p.k1 = -0.1;
  const rice::sim::LensModel lens(p, cv::Size(1001, 801));
  const double x = 30.0 / 100.0; // normalised
  const cv::Point2d px = lens.to_px({30.0, 0.0});
  EXPECT_NEAR(px.x, 500.0 + 1000.0 * x * (1 - 0.1 * x * x), 1e-9);
  EXPECT_NEAR(px.y, 400.0, 1e-9);
}

TEST(LensModel, InverseUndoesTheForwardModel) {
  const rice::sim::LensModel lens(rice::sim::lens_preset("8mm", 12.0),
                                  cv::Size(1360, 1024));
  EXPECT_FALSE(lens.is_identity());
  for (double x = -60; x <= 60; x += 15)
    for (double y = -45; y <= 45; y += 15) {
      const cv::Point2d back = lens.to_mm(lens.to_px({x, y}));
      EXPECT_NEAR(back.x, x, 1e-7);
      EXPECT_NEAR(back.y, y, 1e-7);
    }
}

TEST(LensModel, ScaleAtThePrincipalPointIsPixelsPerMm) {
  const rice::sim::LensModel lens(rice::sim::lens_preset("16mm", 12.0),
                                  cv::Size(1360, 1024));
  EXPECT_NEAR(lens.pixels_per_mm_at({0, 0}, 0.0), 12.0, 12.0 * 1e-4);
  // Barrel distortion: smaller scale away from the centre.
  const rice::sim::LensModel strong(rice::sim::lens_preset("8mm", 12.0),
                                    cv::Size(1360, 1024));
  EXPECT_LT(strong.pixels_per_mm_at({50, 35}, 0.0), 0.93 * 12.0);
}

TEST(LensModel, PresetsAndValidation) {
  EXPECT_EQ(rice::sim::lens_preset_names().size(), 3u);
  EXPECT_THROW(rice::sim::lens_preset("fisheye"), std::invalid_argument);
  rice::sim::LensParams p;
  p.k1 = -0.1; // distortion without a focal length
  EXPECT_THROW(rice::sim::LensModel(p, cv::Size(10, 10)),
               std::invalid_argument);
  p = rice::sim::lens_preset("8mm");
  p.tilt_x_deg = 45;
  EXPECT_THROW(rice::sim::LensModel(p, cv::Size(10, 10)),
               std::invalid_argument);
}

} // namespace
