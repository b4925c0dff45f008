#include "calib/calibration.h"
#include "calib/brown_model.h"
#include "calib/lattice_scale_model.h"
#include "calib/prm_model.h"
#include "calib_test_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

// mm = A px + b: a model whose Jacobian is A everywhere, for the default
// central difference.
class AffineModel final : public rice::PlaneModel {
public:
  rice::CalibrationMethod method() const override {
    return rice::CalibrationMethod::prm;
  }
  cv::Point2d to_mm(cv::Point2d px) const override {
    return {0.1 * px.x + 0.02 * px.y + 3, -0.01 * px.x + 0.2 * px.y};
  }
};

TEST(Calibration, UniformScaleDividesByPixelsPerMm) {
  const rice::Calibration c = rice::Calibration::uniform(12.0);
  EXPECT_EQ(c.method(), rice::CalibrationMethod::uniform);
  const cv::Point2d mm = c.to_mm({120.0, -60.0});
  EXPECT_DOUBLE_EQ(mm.x, 10.0);
  EXPECT_DOUBLE_EQ(mm.y, -5.0);
  EXPECT_TRUE(c.image_size().empty());
}

TEST(Calibration, UniformJacobianAreaAndScale) {
  const rice::Calibration c = rice::Calibration::uniform(8.0);
  const cv::Matx22d j = c.jacobian({5, 7});
  EXPECT_DOUBLE_EQ(j(0, 0), 0.125);
  EXPECT_DOUBLE_EQ(j(1, 1), 0.125);
  EXPECT_DOUBLE_EQ(j(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(c.pixel_area_mm2({5, 7}), 1.0 / 64.0);
  EXPECT_DOUBLE_EQ(c.pixels_per_mm_at({100, 3}), 8.0);
}

TEST(Calibration, UniformRejectsBadScale) {
  EXPECT_THROW(rice::Calibration::uniform(0.0), std::invalid_argument);
  EXPECT_THROW(rice::Calibration::uniform(-3.0), std::invalid_argument);
  EXPECT_THROW(rice::Calibration::uniform(std::nan("")), std::invalid_argument);
}

TEST(Calibration, DefaultJacobianIsTheCentralDifference) {
  const rice::Calibration c(std::make_shared<AffineModel>(), cv::Size(100, 80));
  const cv::Matx22d j = c.jacobian({40, 30});
  EXPECT_NEAR(j(0, 0), 0.1, 1e-12);
  EXPECT_NEAR(j(0, 1), 0.02, 1e-12);
  EXPECT_NEAR(j(1, 0), -0.01, 1e-12);
  EXPECT_NEAR(j(1, 1), 0.2, 1e-12);
  EXPECT_NEAR(c.pixel_area_mm2({0, 0}), 0.1 * 0.2 + 0.02 * 0.01, 1e-12);
  EXPECT_EQ(c.image_size(), cv::Size(100, 80));
}

TEST(Calibration, VectorToMmMapsEachPoint) {
  const rice::Calibration c = rice::Calibration::uniform(2.0);
  std::vector<cv::Point2d> mm;
  c.to_mm({{2, 4}, {6, 8}}, mm);
  ASSERT_EQ(mm.size(), 2u);
  EXPECT_DOUBLE_EQ(mm[1].x, 3.0);
  EXPECT_DOUBLE_EQ(mm[1].y, 4.0);
}

TEST(Calibration, FittedModelNeedsAnImageSizeAndAModel) {
  EXPECT_THROW(rice::Calibration(std::make_shared<AffineModel>(), cv::Size()),
               std::invalid_argument);
  EXPECT_THROW(rice::Calibration(nullptr, cv::Size(10, 10)),
               std::invalid_argument);
}

TEST(Calibration, MethodNamesParseBothWays) {
  for (auto m : {rice::CalibrationMethod::uniform, rice::CalibrationMethod::prm,
                 rice::CalibrationMethod::lse, rice::CalibrationMethod::slse,
                 rice::CalibrationMethod::bdm})
    EXPECT_EQ(rice::parse_calibration_method(rice::to_string(m)), m);
  EXPECT_STREQ(rice::thesis_name(rice::CalibrationMethod::uniform),
               "UNCALIBRATED");
  EXPECT_STREQ(rice::thesis_name(rice::CalibrationMethod::slse), "SLSE");
  try {
    rice::parse_calibration_method("PRM3");
    FAIL() << "no exception";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("prm, lse, slse, bdm"),
              std::string::npos)
        << e.what();
  }
}

} // namespace

TEST(Calibration, ScaledSeesTheSameViewInAResampledFrame) {
  // A frame downscaled by (0.5, 0.25): its pixel (x, y) is the calibrated
  // frame's (2x, 4y), so it maps to the same mm, and a pixel covers 8 of the old.
  const rice::Calibration c(std::make_shared<AffineModel>(), cv::Size(400, 200));
  const rice::Calibration half = c.scaled(0.5, 0.25);
  EXPECT_EQ(half.image_size(), cv::Size(200, 50));
  EXPECT_EQ(half.method(), rice::CalibrationMethod::prm);
  for (const cv::Point2d p : {cv::Point2d(0, 0), cv::Point2d(10, 7), cv::Point2d(199, 49)}) {
    const cv::Point2d a = half.to_mm(p), b = c.to_mm(cv::Point2d(2 * p.x, 4 * p.y));
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
  }
  EXPECT_NEAR(half.pixel_area_mm2({20, 10}), 8 * c.pixel_area_mm2({40, 40}), 1e-12);
  // Scale 1 is the calibration itself; a uniform calibration stays size-free.
  EXPECT_EQ(c.scaled(1.0, 1.0).image_size(), c.image_size());
  EXPECT_TRUE(rice::Calibration::uniform(12.0).scaled(2.0, 2.0).image_size().empty());
  EXPECT_NEAR(rice::Calibration::uniform(12.0).scaled(2.0, 2.0).pixels_per_mm_at({5, 5}), 24.0, 1e-9);
  EXPECT_THROW(c.scaled(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(c.scaled(1.0, std::nan("")), std::invalid_argument);
}

// The batch points_to_mm reached through each fitted model's own type (not
// only through PlaneModel&): the same values as to_mm point by point.
template <typename Model>
void expect_batch_equals_each_point(const Model& model, const std::vector<cv::Point2d>& px) {
  std::vector<cv::Point2d> mm(3, cv::Point2d(-1, -1));  // resized by the call
  model.points_to_mm(px, mm);
  ASSERT_EQ(mm.size(), px.size());
  for (size_t i = 0; i < px.size(); ++i) {
    const cv::Point2d each = model.to_mm(px[i]);
    EXPECT_EQ(mm[i].x, each.x) << "point " << px[i];
    EXPECT_EQ(mm[i].y, each.y) << "point " << px[i];
  }
}

TEST(Calibration, BatchToMmThroughEachDerivedModel) {
  // 2 mm lattice under the 8 mm lens, 640 x 480: the three fitted models.
  const cv::Size size(640, 480);
  const rice::sim::LensModel lens(calib_test::lens_8mm_for(size.width), size);
  const rice::TargetDetection d = calib_test::synthetic_detection(
      [&](cv::Point2d w) { return lens.to_px(w); }, 21, 15, 2.0, size);
  std::vector<cv::Point2d> px;
  for (double y = 3.25; y < size.height; y += 47.5)
    for (double x = 1.5; x < size.width; x += 61.75) px.emplace_back(x, y);
  expect_batch_equals_each_point(rice::PrmModel::fit(d, 3), px);
  expect_batch_equals_each_point(rice::LatticeScaleModel::fit(d, {}), px);
  const cv::Matx33d camera(640, 0, 320, 0, 640, 240, 0, 0, 1);
  expect_batch_equals_each_point(rice::BrownModel(camera, {-0.1, 0.01, 2e-4, -1e-4, 0}, cv::Matx33d::eye(), 20), px);
  expect_batch_equals_each_point(rice::PrmModel::fit(d, 3), std::vector<cv::Point2d>{});
}
