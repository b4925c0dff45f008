#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "eval/eval_scenes.h"
#include "sim/kernel_outline.h"

namespace {

TEST(EvalKernels, AreRiceSizedAndCentred) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  ASSERT_EQ(kernels.size(), 9u);
  for (size_t i = 0; i < kernels.size(); ++i) {
    const rice::sim::FeretMeasure f = rice::sim::feret_measure(kernels[i]);
    // Head kernels 6.6 +- 2.5 sd of 0.25 mm; broken ones (every fourth) 0.45..0.7 of that.
    const double lo = (i % 4 == 3 ? 0.45 * 5.9 : 5.9) * 12, hi = (i % 4 == 3 ? 0.7 * 7.3 : 7.3) * 12;
    EXPECT_GE(f.length, lo - 1) << i;
    EXPECT_LE(f.length, hi + 1) << i;
    const cv::Point2d c = rice::sim::polygon_centroid(kernels[i]);
    EXPECT_NEAR(c.x, 0.0, 1e-6);
    EXPECT_NEAR(c.y, 0.0, 1e-6);
  }
  EXPECT_THROW(rice::make_eval_kernels(0, 12.0, 1), std::invalid_argument);
}

TEST(EvalScene, TruthMaskHasThePolygonsArea) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  rice::EvalSceneSpec spec;
  spec.noise_sd = 0.0;
  const rice::EvalScene scene = rice::render_eval_scene(kernels, spec);
  double polygon_area = 0.0;
  for (const auto& k : kernels) polygon_area += rice::sim::polygon_area(k);
  EXPECT_NEAR(cv::countNonZero(scene.truth_mask), polygon_area, 0.01 * polygon_area);
  ASSERT_EQ(scene.kernel_rois.size(), 9u);
  int in_rois = 0;
  for (const cv::Rect& roi : scene.kernel_rois) in_rois += cv::countNonZero(scene.truth_mask(roi));
  EXPECT_EQ(in_rois, cv::countNonZero(scene.truth_mask));  // every truth pixel in exactly one ROI
}

TEST(EvalScene, LevelsFollowTheSpec) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  rice::EvalSceneSpec spec;
  spec.illumination_falloff = 0.0;
  spec.noise_sd = 0.0;
  spec.background_level = 3.0;
  spec.foreground_mean = 112.0;
  const rice::EvalScene clean = rice::render_eval_scene(kernels, spec);
  EXPECT_NEAR(clean.background_mean, 3.0, 0.1);    // a few partly covered pixels
  EXPECT_NEAR(clean.foreground_mean, 112.0, 2.0);  // scaled to the target, edges rounded
  spec.dust_layers = {{14.0, 6.0}};
  const rice::EvalScene dusty = rice::render_eval_scene(kernels, spec);
  EXPECT_NEAR(dusty.background_mean, 17.0, 0.5);  // plate 3 + dust 14 (clipping at 0 adds little)
  // Same plate seed, same dust: the background is identical.
  const rice::EvalScene again = rice::render_eval_scene(kernels, spec);
  EXPECT_EQ(cv::countNonZero(again.image != dusty.image), 0);
}

TEST(EvalScene, DrawsTheFormationAboutEachCentre) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  rice::EvalSceneSpec spec;
  spec.noise_sd = 0.0;
  spec.spacing_px = 100.0;
  spec.formation_centres = {{200, 200}, {1100, 200}, {680, 800}};
  const rice::EvalScene scene = rice::render_eval_scene(kernels, spec);
  ASSERT_EQ(scene.kernel_rois.size(), 27u);
  double polygon_area = 0.0;
  for (const auto& k : kernels) polygon_area += rice::sim::polygon_area(k);
  EXPECT_NEAR(cv::countNonZero(scene.truth_mask), 3 * polygon_area, 0.01 * 3 * polygon_area);
  int in_rois = 0;
  for (const cv::Rect& roi : scene.kernel_rois) in_rois += cv::countNonZero(scene.truth_mask(roi));
  EXPECT_EQ(in_rois, cv::countNonZero(scene.truth_mask));  // every truth pixel in exactly one ROI
  // The ROIs come formation by formation: the first nine lie about the first centre.
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_LT(scene.kernel_rois[i].x, 400) << i;
    EXPECT_LT(scene.kernel_rois[i].y, 400) << i;
  }
  // The corner formation (r near 1) is lit less than the centre one under fall-off.
  spec.illumination_falloff = 0.5;
  const rice::EvalScene lit = rice::render_eval_scene(kernels, spec);
  EXPECT_LT(cv::mean(lit.image(scene.kernel_rois[4]), lit.truth_mask(scene.kernel_rois[4]))[0],
            0.85 * cv::mean(lit.image(scene.kernel_rois[22]), lit.truth_mask(scene.kernel_rois[22]))[0]);
}

TEST(EvalScene, RefusesKernelsThatOverlap) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  rice::EvalSceneSpec spec;
  spec.formation_centres = {{500, 512}, {560, 512}};
  EXPECT_THROW(rice::render_eval_scene(kernels, spec), std::invalid_argument);
  spec.formation_centres.clear();
  spec.spacing_px = 20.0;
  EXPECT_THROW(rice::render_eval_scene(kernels, spec), std::invalid_argument);
}

TEST(EvalScene, RefusesAFormationOutsideTheFrame) {
  const auto kernels = rice::make_eval_kernels(9, 12.0, 3);
  rice::EvalSceneSpec spec;
  spec.formation_centre = {60, 512};
  EXPECT_THROW(rice::render_eval_scene(kernels, spec), std::invalid_argument);
  spec = rice::EvalSceneSpec{};
  spec.illumination_falloff = 2.0;
  EXPECT_THROW(rice::render_eval_scene(kernels, spec), std::invalid_argument);
}

}  // namespace
