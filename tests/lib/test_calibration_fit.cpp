#include <gtest/gtest.h>

#include "calib/calibration_fit.h"
#include "calib_test_targets.h"

namespace {

// The acceptance of issue #4: fitted on one full-frame target under the 8 mm
// lens, measured on a second at another rotation and position.
class EightMmLens : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const rice::sim::LensParams lens = rice::sim::lens_preset("8mm", 12.0);
    fitted_ = new rice::sim::RenderedTarget(calib_test::render(1360, 1024, lens, 0.0, {0, 0}, 1));
    check_ = new rice::sim::RenderedTarget(calib_test::render(1360, 1024, lens, 33.0, {0.7, -1.1}, 2));
    check_detection_ = new rice::TargetDetection(rice::detect_target(check_->image, {}));
  }
  static void TearDownTestSuite() {
    delete fitted_;
    delete check_;
    delete check_detection_;
  }
  static rice::FiguresOfMerit checked(rice::CalibrationMethod method) {
    rice::CalibrationFitParams p;
    p.method = method;
    const rice::CalibrationFit fit = rice::fit_calibration(fitted_->image, {}, p);
    return rice::evaluate_calibration(*check_detection_, fit.calibration);
  }
  static rice::sim::RenderedTarget* fitted_;
  static rice::sim::RenderedTarget* check_;
  static rice::TargetDetection* check_detection_;
};
rice::sim::RenderedTarget* EightMmLens::fitted_ = nullptr;
rice::sim::RenderedTarget* EightMmLens::check_ = nullptr;
rice::TargetDetection* EightMmLens::check_detection_ = nullptr;

TEST_F(EightMmLens, UncalibratedIsAsBadAsTheThesisLens) {
  const rice::FiguresOfMerit f = rice::evaluate_calibration(*check_detection_, rice::Calibration::uniform(12.0));
  EXPECT_GT(f.orthogonal.eps_sigma_um, 150.0);  // Table 3.2, 8 mm: 249.6 um
}

TEST_F(EightMmLens, PrmMeetsTheTargetOnAnotherImage) {
  const rice::FiguresOfMerit f = checked(rice::CalibrationMethod::prm);
  EXPECT_LE(f.orthogonal.eps_sigma_um, 15.0);
  EXPECT_LE(f.orthogonal.eps_mu_um, 3.0);
  EXPECT_LE(f.diagonal.eps_sigma_um, 15.0);
  EXPECT_LE(f.diagonal.eps_mu_um, 3.0);
}

TEST_F(EightMmLens, SlseMeetsTheTargetOnAnotherImage) {
  const rice::FiguresOfMerit f = checked(rice::CalibrationMethod::slse);
  EXPECT_LE(f.orthogonal.eps_sigma_um, 15.0);
  EXPECT_LE(f.orthogonal.eps_mu_um, 3.0);
  EXPECT_LE(f.diagonal.eps_sigma_um, 15.0);
  EXPECT_LE(f.diagonal.eps_mu_um, 3.0);
}

TEST_F(EightMmLens, FitReportsBeforeAfterAndResiduals) {
  rice::CalibrationFitParams p;
  const rice::CalibrationFit fit = rice::fit_calibration(fitted_->image, {}, p);
  EXPECT_EQ(fit.calibration.method(), rice::CalibrationMethod::prm);
  EXPECT_EQ(fit.calibration.image_size(), cv::Size(1360, 1024));
  EXPECT_GT(fit.before.orthogonal.eps_sigma_um, 10 * fit.after.orthogonal.eps_sigma_um);
  ASSERT_EQ(fit.residuals_um.size(), fit.detection.points.size());
  double sum = 0;
  for (double r : fit.residuals_um) sum += r;
  EXPECT_LT(sum / fit.residuals_um.size(),
            20.0);  // microns, the mean distance to the exact lattice
}

TEST(CalibrationFit, UncalibratedScaleFromTheTargetWhenAskedFor) {
  const auto d =
      calib_test::synthetic_detection([](cv::Point2d w) { return w * 9.0; }, 10, 10, 2.0, cv::Size(200, 200));
  rice::TargetDetection with_pitch = d;
  with_pitch.pitch_px_estimate = 18.0;
  rice::CalibrationFitParams p;
  p.uncalibrated_pixels_per_mm = 0;  // psi = d_mu / G_d (§3.1.5)
  EXPECT_NEAR(rice::uncalibrated(with_pitch, p).pixels_per_mm_at({0, 0}), 9.0, 1e-9);
  p.uncalibrated_pixels_per_mm = 12;
  EXPECT_NEAR(rice::uncalibrated(with_pitch, p).pixels_per_mm_at({0, 0}), 12.0, 1e-9);
}

TEST(CalibrationFit, NoTargetThrowsTargetNotFound) {
  const cv::Mat blank(200, 300, CV_8UC1, cv::Scalar(128));
  EXPECT_THROW(rice::fit_calibration(blank, {}, {}), rice::TargetNotFound);
}

TEST(CalibrationFit, EveryMethodFitsASmallTarget) {
  const auto t = calib_test::render(480, 360, calib_test::lens_8mm_for(480), 5.0);
  const rice::TargetDetection d = rice::detect_target(t.image, {});
  for (auto m : {rice::CalibrationMethod::uniform, rice::CalibrationMethod::prm, rice::CalibrationMethod::lse,
                 rice::CalibrationMethod::slse, rice::CalibrationMethod::bdm}) {
    rice::CalibrationFitParams p;
    p.method = m;
    const rice::Calibration c = rice::fit_calibration(d, t.image.size(), p);
    EXPECT_EQ(c.method(), m);
    if (m != rice::CalibrationMethod::uniform) {
      EXPECT_LT(rice::evaluate_calibration(d, c).orthogonal.eps_sigma_um, 20.0) << rice::to_string(m);
    }
  }
}

}  // namespace
