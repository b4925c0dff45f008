#include "calib/calibration.h"

#include <gtest/gtest.h>

#include <memory>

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
