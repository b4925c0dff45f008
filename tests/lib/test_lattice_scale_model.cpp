#include <gtest/gtest.h>

#include "calib/lattice_scale_model.h"
#include "calib_test_targets.h"

namespace {

// An affine image: px = A w + b. First-order maps are exact for it.
cv::Point2d affine_px(cv::Point2d w) { return {200 + 11.0 * w.x - 2.0 * w.y, 150 + 1.5 * w.x + 12.0 * w.y}; }
cv::Point2d affine_mm(cv::Point2d p) {
  const cv::Matx22d a(11.0, -2.0, 1.5, 12.0);
  const cv::Vec2d w = a.inv() * cv::Vec2d(p.x - 200, p.y - 150);
  return {w[0], w[1]};
}

TEST(LatticeScaleModel, ExactForAnAffineImageWhateverTheVariant) {
  const auto d = calib_test::synthetic_detection(affine_px, 15, 11, 2.0, cv::Size(400, 300));
  for (bool smoothed : {false, true})
    for (bool interpolate : {false, true}) {
      rice::LatticeScaleParams p;
      p.smoothed = smoothed;
      p.interpolate = interpolate;
      const rice::LatticeScaleModel m = rice::LatticeScaleModel::fit(d, p);
      EXPECT_EQ(m.method(), smoothed ? rice::CalibrationMethod::slse : rice::CalibrationMethod::lse);
      for (const cv::Point2d px : {cv::Point2d(201.3, 149.2), cv::Point2d(250.5, 190.1), cv::Point2d(5, 5)}) {
        const cv::Point2d e = m.to_mm(px) - affine_mm(px);
        EXPECT_LT(std::hypot(e.x, e.y), 1e-9) << px << " smoothed " << smoothed << " interpolate " << interpolate;
      }
    }
}

TEST(LatticeScaleModel, FollowsEightMmDistortionBetweenControlPoints) {
  const cv::Size size(1360, 1024);
  const rice::sim::LensModel lens(rice::sim::lens_preset("8mm"), size);
  const auto d = calib_test::synthetic_detection([&](cv::Point2d w) { return lens.to_px(w); }, 49, 37, 2.0, size);
  rice::LatticeScaleParams p;
  p.smoothed = true;
  const rice::LatticeScaleModel m = rice::LatticeScaleModel::fit(d, p);
  double worst = 0;
  for (double x = -40.3; x < 40; x += 3.7)
    for (double y = -30.1; y < 30; y += 3.3) {
      const cv::Point2d e = m.to_mm(lens.to_px({x, y})) - cv::Point2d(x, y);
      worst = std::max(worst, std::hypot(e.x, e.y));
    }
  // Second-order error of a first-order map over half a cell (12 px) of the 8
  // mm lens: a few microns.
  EXPECT_LT(worst, 0.005);
}

TEST(LatticeScaleModel, SmoothingAveragesTheStepsWithAReducedKernelAtTheBorder) {
  // Steps that alternate along the rows: SLSE's Gaussian average lies between
  // them, renormalised at the border (a corner node's smoothed step is an
  // average of existing nodes only: between the two values).
  auto d = calib_test::synthetic_detection([](cv::Point2d w) { return w * 10.0 + cv::Point2d(100, 100); }, 9, 9, 2.0,
                                           cv::Size(300, 300));
  for (auto& c : d.points) c.image_px.x += (c.lattice.x % 2 == 0) ? 0.0 : 1.0;
  rice::LatticeScaleParams p;
  p.smoothed = true;
  p.kernel_size = 5;
  p.sigma = 2.0;
  const rice::LatticeScaleModel m = rice::LatticeScaleModel::fit(d, p);
  for (const auto& n : m.nodes()) {
    EXPECT_GT(n.col_step_px.x, 19.0);
    EXPECT_LT(n.col_step_px.x, 21.0);
    EXPECT_NEAR(n.row_step_px.y, 20.0, 1e-9);
  }
  EXPECT_THROW(rice::LatticeScaleModel::fit(d, {true, 4, 2.0, true}), std::invalid_argument);
}

TEST(LatticeScaleModel, MissingControlPointsAreBridged) {
  auto d = calib_test::synthetic_detection(affine_px, 15, 11, 2.0, cv::Size(400, 300));
  d.points.erase(d.points.begin() + 60);  // an interior point
  const rice::LatticeScaleModel m = rice::LatticeScaleModel::fit(d, {});
  for (double x = 100; x < 300; x += 7.1) {
    const cv::Point2d e = m.to_mm({x, 160.3}) - affine_mm({x, 160.3});
    EXPECT_LT(std::hypot(e.x, e.y), 1e-9);
  }
}

TEST(LatticeScaleModel, RejectsDuplicateNodes) {
  std::vector<rice::LatticeNode> nodes(4, rice::LatticeNode{{0, 0}, {0, 0}, {0, 0}, {10, 0}, {0, 10}});
  EXPECT_THROW(rice::LatticeScaleModel(nodes, 2.0, {}), std::invalid_argument);
}

}  // namespace
