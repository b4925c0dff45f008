#include <gtest/gtest.h>

#include "calib/prm_model.h"
#include "calib_test_targets.h"

namespace {

// An exact cubic map from image to world, so the fit must recover it: world(u,
// v) in normalised coordinates un = (u - 319.5) / 320, vn = (v - 239.5) / 320.
cv::Point2d cubic_world(cv::Point2d px) {
  const double u = (px.x - 319.5) / 320.0, v = (px.y - 239.5) / 320.0;
  return {1.0 + 30 * u + 0.5 * v + 0.8 * u * u * u - 0.3 * u * v * v,
          -2.0 + 0.2 * u + 31 * v + 0.4 * v * v * v + 0.1 * u * u};
}

TEST(PrmModel, TermCountsFollowTheDegree) {
  EXPECT_EQ(rice::PrmModel::term_count(3), 10);  // eq. 3.3: x00 .. x03
  EXPECT_EQ(rice::PrmModel::term_count(1), 3);
}

TEST(PrmModel, RecoversACubicMapExactly) {
  // Control points: a lattice of image points (world from the cubic), so the
  // fit is exact.
  rice::TargetDetection d;
  d.image_size = cv::Size(640, 480);
  for (int y = 10; y < 480; y += 40)
    for (int x = 10; x < 640; x += 40)
      d.points.push_back({{double(x), double(y)}, {0, 0}, cubic_world({double(x), double(y)}), 80});
  const rice::PrmModel m = rice::PrmModel::fit(d, 3);
  for (const cv::Point2d p : {cv::Point2d(3.3, 470.1), cv::Point2d(321.7, 200.2), cv::Point2d(600, 20)}) {
    const cv::Point2d e = m.to_mm(p) - cubic_world(p);
    EXPECT_LT(std::hypot(e.x, e.y), 1e-9);
  }
  EXPECT_NEAR(m.x_coefficients()[0], 1.0, 1e-9);   // x00
  EXPECT_NEAR(m.x_coefficients()[1], 30.0, 1e-9);  // x10
  EXPECT_NEAR(m.y_coefficients()[9], 0.4, 1e-9);   // y03
}

TEST(PrmModel, AnalyticJacobianMatchesDifferences) {
  rice::TargetDetection d;
  d.image_size = cv::Size(640, 480);
  for (int y = 10; y < 480; y += 40)
    for (int x = 10; x < 640; x += 40)
      d.points.push_back({{double(x), double(y)}, {0, 0}, cubic_world({double(x), double(y)}), 80});
  const rice::PrmModel m = rice::PrmModel::fit(d, 3);
  const cv::Point2d p(100.5, 400.25);
  const double h = 1e-4;
  const cv::Point2d dx = (m.to_mm(p + cv::Point2d(h, 0)) - m.to_mm(p - cv::Point2d(h, 0))) / (2 * h);
  const cv::Point2d dy = (m.to_mm(p + cv::Point2d(0, h)) - m.to_mm(p - cv::Point2d(0, h))) / (2 * h);
  const cv::Matx22d j = m.jacobian(p);
  EXPECT_NEAR(j(0, 0), dx.x, 1e-7);
  EXPECT_NEAR(j(1, 0), dx.y, 1e-7);
  EXPECT_NEAR(j(0, 1), dy.x, 1e-7);
  EXPECT_NEAR(j(1, 1), dy.y, 1e-7);
}

TEST(PrmModel, FitsTheLensWellInsideTheField) {
  const cv::Size size(1360, 1024);
  const rice::sim::LensModel lens(rice::sim::lens_preset("16mm"), size);
  const auto d = calib_test::synthetic_detection([&](cv::Point2d w) { return lens.to_px(w); }, 55, 41, 2.0, size);
  const rice::PrmModel m = rice::PrmModel::fit(d, 3);
  // Mild distortion: the cubic leaves under 2 um at the lattice's inner points.
  for (const cv::Point2d w : {cv::Point2d(1.0, 1.0), cv::Point2d(-31, 21), cv::Point2d(40.5, -30.3)}) {
    const cv::Point2d e = m.to_mm(lens.to_px(w)) - w;
    EXPECT_LT(std::hypot(e.x, e.y), 0.002) << w;
  }
}

TEST(PrmModel, Validation) {
  rice::TargetDetection d;
  d.image_size = cv::Size(64, 48);
  for (int k = 0; k < 19; ++k) d.points.push_back({{double(k), double(k % 5)}, {0, 0}, {double(k), 0.0}, 80});
  EXPECT_THROW(rice::PrmModel::fit(d, 3), std::invalid_argument);  // 19 < 2 * 10
  EXPECT_THROW(rice::PrmModel(3, {0, 0}, 1.0, std::vector<double>(9), std::vector<double>(10)), std::invalid_argument);
  EXPECT_THROW(rice::PrmModel(3, {0, 0}, 0.0, std::vector<double>(10), std::vector<double>(10)), std::invalid_argument);
  EXPECT_THROW(rice::PrmModel(9, {0, 0}, 1.0, std::vector<double>(55), std::vector<double>(55)), std::invalid_argument);
}

}  // namespace
