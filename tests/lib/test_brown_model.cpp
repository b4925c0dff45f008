#include "calib/brown_model.h"

#include <gtest/gtest.h>

#include "calib_test_targets.h"

namespace {

TEST(BrownModel, CoefficientsGiveTheAnalyticInverse) {
  // No distortion, plane = normalised coordinates * 100 mm: to_mm(u) = (u - c)
  // / f * 100.
  const cv::Matx33d camera(1000, 0, 500, 0, 1000, 400, 0, 0, 1);
  const cv::Matx33d plane(100, 0, 0, 0, 100, 0, 0, 0, 1);
  const rice::BrownModel m(camera, {0, 0, 0, 0, 0}, plane, 4);
  const cv::Point2d mm = m.to_mm({700, 300});
  EXPECT_NEAR(mm.x, 20.0, 1e-12);
  EXPECT_NEAR(mm.y, -10.0, 1e-12);
}

TEST(BrownModel, InverseIterationUndoesRadialAndTangentialDistortion) {
  // eq. 2.8, 2.9 forward by hand, then eq. 2.10, 2.11 back.
  const double k1 = -0.1, k2 = 0.01, p1 = 2e-4, p2 = -1e-4;
  const double x = 0.4, y = -0.3, r2 = x * x + y * y,
               radial = 1 + k1 * r2 + k2 * r2 * r2;
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  const rice::BrownModel m(cv::Matx33d(1000, 0, 0, 0, 1000, 0, 0, 0, 1),
                           {k1, k2, p1, p2, 0}, cv::Matx33d::eye(), 20);
  const cv::Point2d back = m.to_mm({1000 * xd, 1000 * yd});
  EXPECT_NEAR(back.x, x, 1e-10);
  EXPECT_NEAR(back.y, y, 1e-10);
}

TEST(BrownModel, FitRecoversTheSimulatedLens) {
  const cv::Size size(1360, 1024);
  const rice::sim::LensModel lens(rice::sim::lens_preset("8mm"), size);
  const auto d = calib_test::synthetic_detection(
      [&](cv::Point2d w) { return lens.to_px(w); }, 55, 41, 2.0, size);
  double rms = -1;
  const rice::BrownModel m =
      rice::BrownModel::fit(d, {1240.0, false, 20}, &rms);
  EXPECT_LT(rms, 0.01); // exact control points: the model is the simulator's
  for (const cv::Point2d w : {cv::Point2d(0.3, 0.7), cv::Point2d(-45.1, 33.2),
                              cv::Point2d(50.5, -38.5)}) {
    const cv::Point2d e = m.to_mm(lens.to_px(w)) - w;
    EXPECT_LT(std::hypot(e.x, e.y), 0.002) << w;
  }
  EXPECT_NEAR(m.distortion()[0], -0.105, 0.01); // k1 of the preset
}

TEST(BrownModel, Validation) {
  EXPECT_THROW(rice::BrownModel(cv::Matx33d::zeros(), {0, 0, 0, 0, 0},
                                cv::Matx33d::eye()),
               std::invalid_argument);
  EXPECT_THROW(rice::BrownModel(cv::Matx33d::eye(), {0, 0, 0, 0, 0},
                                cv::Matx33d::eye(), 0),
               std::invalid_argument);
  rice::TargetDetection few;
  few.image_size = cv::Size(10, 10);
  EXPECT_THROW(rice::BrownModel::fit(few), std::invalid_argument);
}

} // namespace
