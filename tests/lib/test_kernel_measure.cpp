#include "length/kernel_measure.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "length/length_measure.h"
#include "length/perimeter.h"

#include "affine_test_model.h"

using namespace rice;

namespace {
using rice_test::AffineModel;
using rice_test::rectangle_boundary;

// Radial distortion about centre: mm = s (1 + k r^2) (px - centre), r in px.
class RadialModel final : public PlaneModel {
 public:
  RadialModel(double mm_per_px, double k, cv::Point2d centre) : s_(mm_per_px), k_(k), c_(centre) {}
  CalibrationMethod method() const override { return CalibrationMethod::bdm; }
  cv::Point2d to_mm(cv::Point2d px) const override {
    const cv::Point2d d = px - c_;
    return s_ * (1.0 + k_ * d.dot(d)) * d;
  }
  cv::Matx22d jacobian(cv::Point2d px) const override {
    const cv::Point2d d = px - c_;
    const double f = 1.0 + k_ * d.dot(d);
    return s_ * cv::Matx22d(f + 2 * k_ * d.x * d.x, 2 * k_ * d.x * d.y, 2 * k_ * d.x * d.y, f + 2 * k_ * d.y * d.y);
  }

 private:
  double s_, k_;
  cv::Point2d c_;
};

Calibration rotated_anisotropic(double angle, double sx, double sy) {
  const double c = std::cos(angle), s = std::sin(angle);
  const cv::Matx22d a = cv::Matx22d(c, -s, s, c) * cv::Matx22d(sx, 0, 0, sy);
  return Calibration(std::make_shared<AffineModel>(a, cv::Point2d(-4.0, 7.0)), cv::Size(400, 300));
}
}  // namespace

TEST(KernelMeasure, RectangleInMillimetres) {
  // 72 x 24 pixels at 12 px/mm: 6 mm x 2 mm, 12 mm^2.
  const Contour c = rectangle_boundary(10, 20, 72, 24);
  KernelMeasureParams p;
  p.pixels_per_mm = 12.0;
  p.definition = LengthDefinition::parallel_principal_axis;
  const KernelMeasure m = measure_kernel(c, 72.0 * 24.0, p);
  EXPECT_NEAR(m.length_mm, 6.0, 1e-9);
  EXPECT_NEAR(m.width_mm, 2.0, 1e-9);
  EXPECT_NEAR(m.area_mm2, 12.0, 1e-9);
  // The length line runs along the long side, through the centre.
  EXPECT_NEAR(std::abs(m.length_end1.x - m.length_end0.x), 72.0, 1.0);
  EXPECT_NEAR(m.length_end0.y, 20 + 11.5, 1e-6);
}

TEST(KernelMeasure, DefaultIsTheFeretLengthOfTheSubpixelBoundary) {
  // docs/length.md: the one combination within 0.03 mm on head and broken simulated kernels.
  EXPECT_EQ(KernelMeasureParams{}.definition, LengthDefinition::rotating_calipers);
  EXPECT_EQ(KernelMeasureParams{}.boundary, BoundaryModel::subpixel);
}

TEST(KernelMeasure, DefinitionChoosesTheLength) {
  // 72 x 24 pixels: the Feret diameter (rotating calipers) is the diagonal,
  // sqrt(72^2 + 24^2) px = 6.325 mm at 12 px/mm; the bounding box is 6 mm.
  const Contour c = rectangle_boundary(10, 20, 72, 24);
  KernelMeasureParams p;
  p.definition = LengthDefinition::rotating_calipers;
  const KernelMeasure feret = measure_kernel(c, 72.0 * 24.0, p);
  EXPECT_NEAR(feret.length_mm, std::hypot(72.0, 24.0) / 12.0, 1e-6);
  EXPECT_NEAR(cv::norm(feret.length_end1 - feret.length_end0), std::hypot(72.0, 24.0), 1e-4);
  EXPECT_NEAR(feret.width_mm, 2.0, 1e-9);  // the width stays the minor-axis extent
  p.definition = LengthDefinition::bounding_box;
  EXPECT_NEAR(measure_kernel(c, 72.0 * 24.0, p).length_mm, 6.0, 1e-9);
}

TEST(KernelMeasure, PerimeterInMillimetres) {
  // 2 (71 + 23) axial steps, 4 turns, plus pi (perimeter.h), over 12 px/mm.
  const KernelMeasure m = measure_kernel(rectangle_boundary(10, 20, 72, 24), 72.0 * 24.0, KernelMeasureParams{});
  EXPECT_NEAR(m.perimeter_mm, (0.980 * 188 - 0.091 * 4 + 3.14159265358979) / 12.0, 1e-9);
}

TEST(KernelMeasure, RejectsBadInput) {
  const Contour c = rectangle_boundary(0, 0, 5, 5);
  KernelMeasureParams p;
  p.pixels_per_mm = 0.0;
  EXPECT_THROW(measure_kernel(c, 25.0, p), std::invalid_argument);
  EXPECT_THROW(measure_kernel(Contour{}, 0.0, KernelMeasureParams{}), std::invalid_argument);
}

TEST(KernelMeasure, UniformCalibrationIsThePixelMeasureOverTheScale) {
  // Every definition through Calibration::uniform(k) equals the pixel
  // measure / k (and the overload without a calibration is that path).
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8UC1);
  cv::ellipse(mask, cv::Point(80, 60), cv::Size(40, 13), 27.0, 0, 360, cv::Scalar(255), cv::FILLED);
  std::vector<Contour> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const Contour& c = contours.at(0);
  const double area_px = cv::countNonZero(mask), k = 12.0;
  for (const LengthDefinition d : all_length_definitions()) {
    KernelMeasureParams p;
    p.pixels_per_mm = k;
    p.definition = d;
    const KernelMeasure old_path = measure_kernel(c, area_px, p);
    const KernelMeasure uniform = measure_kernel(c, area_px, p, Calibration::uniform(k));
    const LengthMeasure px = measure_length(c, d);
    EXPECT_NEAR(uniform.length_mm, px.length / k, 1e-12) << to_string(d);
    // The same segment (a symmetric box may list its ends the other way round).
    const double same = cv::norm(uniform.length_end0 - px.end0) + cv::norm(uniform.length_end1 - px.end1);
    const double swapped = cv::norm(uniform.length_end0 - px.end1) + cv::norm(uniform.length_end1 - px.end0);
    EXPECT_NEAR(std::min(same, swapped), 0.0, 1e-9) << to_string(d);
    EXPECT_EQ(old_path.length_mm, uniform.length_mm);
    EXPECT_EQ(old_path.width_mm, uniform.width_mm);
    EXPECT_NEAR(uniform.area_mm2, area_px / (k * k), 1e-12);
    EXPECT_NEAR(uniform.perimeter_mm, perimeter_px(c) / k, 1e-12);
  }
}

TEST(KernelMeasure, RectangleUnderARotatedAnisotropicScale) {
  // 72 x 24 pixels mapped by R(25 deg) diag(0.08, 0.11) mm/px: a 5.76 x 2.64
  // mm rectangle, rotated. Pixel squares map to 0.08 x 0.11 mm rectangles.
  const int w = 72, h = 24;
  const double sx = 0.08, sy = 0.11;
  const Contour c = rectangle_boundary(10, 20, w, h);
  const Calibration calibration = rotated_anisotropic(25 * CV_PI / 180, sx, sy);
  KernelMeasureParams p;
  p.definition = LengthDefinition::parallel_principal_axis;
  const double long_side = w * sx, short_side = h * sy;
  const KernelMeasure ppa = measure_kernel(c, w * h, p, calibration);
  EXPECT_NEAR(ppa.length_mm, long_side, 1e-9);
  EXPECT_NEAR(ppa.width_mm, short_side, 1e-9);
  EXPECT_NEAR(ppa.area_mm2, w * h * sx * sy, 1e-9);
  // The length line in image pixels: the middle line of the pixel squares.
  EXPECT_NEAR(cv::norm(ppa.length_end0 - cv::Point2d(9.5, 20 + 11.5)), 0.0, 1e-9);
  EXPECT_NEAR(cv::norm(ppa.length_end1 - cv::Point2d(10 + w - 0.5, 20 + 11.5)), 0.0, 1e-9);
  // Perimeter: 2 (w - 1) axial steps of sx, 2 (h - 1) of sy, 4 turns and pi,
  // those at the mean scale sqrt(sx sy) (perimeter.h).
  EXPECT_NEAR(ppa.perimeter_mm,
              0.980 * (2 * (w - 1) * sx + 2 * (h - 1) * sy) + (-0.091 * 4 + CV_PI) * std::sqrt(sx * sy), 1e-9);
  p.definition = LengthDefinition::rotating_calipers;
  EXPECT_NEAR(measure_kernel(c, w * h, p, calibration).length_mm, std::hypot(long_side, short_side), 1e-9);
  p.definition = LengthDefinition::minimum_bounding_box;
  EXPECT_NEAR(measure_kernel(c, w * h, p, calibration).length_mm, long_side, 1e-9);
  // Longest chord: between opposite corner pixel centres, ((w-1) sx, (h-1) sy)
  // in the rectangle's frame, grown by one mapped pixel's extent along it.
  p.definition = LengthDefinition::longest_chord;
  const cv::Point2d chord((w - 1) * sx, (h - 1) * sy);
  const cv::Point2d u = chord / cv::norm(chord);
  EXPECT_NEAR(measure_kernel(c, w * h, p, calibration).length_mm,
              cv::norm(chord) + std::abs(u.x) * sx + std::abs(u.y) * sy, 1e-9);
  // PRINCIPALAXIS: 4 sqrt of the larger variance, (w sx)^2 / 12.
  p.definition = LengthDefinition::principal_axis;
  EXPECT_NEAR(measure_kernel(c, w * h, p, calibration).length_mm, 4 * std::sqrt(long_side * long_side / 12), 1e-9);
}

TEST(KernelMeasure, AnisotropyCanTurnTheLongAxis) {
  // 40 x 30 pixels at 0.05 x 0.1 mm/px is 2 mm along x and 3 mm along y:
  // the length runs along image y.
  const Contour c = rectangle_boundary(5, 5, 40, 30);
  KernelMeasureParams p;
  p.definition = LengthDefinition::parallel_principal_axis;
  const KernelMeasure m = measure_kernel(c, 40 * 30, p, rotated_anisotropic(0.0, 0.05, 0.1));
  EXPECT_NEAR(m.length_mm, 3.0, 1e-9);
  EXPECT_NEAR(m.width_mm, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(m.length_end1.y - m.length_end0.y), 30.0, 1e-9);
}

TEST(KernelMeasure, AreaIsTheSumOfCalibratedPixelAreas) {
  // Eq. 4.13 under radial distortion, summed here pixel by pixel with d_g d_h
  // the forward distances to the right and lower neighbours, against the
  // measure's sigma-point mean of |det J|. A kernel far off-centre, where the
  // scale changes by 4 % across the frame.
  const cv::Point2d centre(680, 512);
  const Calibration calibration(std::make_shared<RadialModel>(1.0 / 12.0, 2e-8, centre), cv::Size(1360, 1024));
  cv::Mat mask = cv::Mat::zeros(1024, 1360, CV_8UC1);
  cv::ellipse(mask, cv::Point(1200, 150), cv::Size(40, 12), 35.0, 0, 360, cv::Scalar(255), cv::FILLED);
  std::vector<Contour> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double reference = 0.0;
  int n = 0;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<uint8_t>(y, x)) continue;
      ++n;
      const cv::Point2d p = calibration.to_mm(cv::Point2d(x, y));
      const double d_g = cv::norm(calibration.to_mm(cv::Point2d(x + 1, y)) - p);
      const double d_h = cv::norm(calibration.to_mm(cv::Point2d(x, y + 1)) - p);
      reference += d_g * d_h;
    }
  const KernelMeasure m = measure_kernel(contours.at(0), n, KernelMeasureParams{}, calibration);
  // d_g d_h is a forward difference (half a pixel off centre, first order
  // in the scale's gradient: 1e-4 here) and the area of a rectangle, not the
  // parallelogram (second order in the shear).
  EXPECT_NEAR(m.area_mm2 / reference, 1.0, 2e-4);
  EXPECT_GT(std::abs(m.area_mm2 / (n / 144.0) - 1.0), 0.01);  // the distortion is not negligible here
}

TEST(KernelMeasure, SubpixelBoundaryOfAnEllipse) {
  // An area-sampled ellipse of semi-axes 42 x 12.5 px at 33 degrees: on the
  // sub-pixel boundary PARALLELPRINCIPALAXIS and ROTATINGCALIPERS are 2a
  // within 0.1 px, the width 2b within 0.2 px (an extreme of points that
  // scatter by +-0.07 px, at both sides); the pixel squares read it longer.
  const double a = 42.0, b = 12.5, angle = 33 * CV_PI / 180;
  const cv::Point2d centre(70.3, 50.6);
  constexpr int kSub = 16;
  cv::Mat frame(100, 140, CV_8UC1);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x) {
      int count = 0;
      for (int j = 0; j < kSub; ++j)
        for (int i = 0; i < kSub; ++i) {
          const double dx = x - 0.5 + (i + 0.5) / kSub - centre.x, dy = y - 0.5 + (j + 0.5) / kSub - centre.y;
          const double u = (dx * c + dy * s) / a, v = (-dx * s + dy * c) / b;
          count += u * u + v * v <= 1.0 ? 1 : 0;
        }
      frame.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(14 + 200.0 * count / (kSub * kSub));
    }
  std::vector<Contour> contours;
  cv::findContours(frame > 114, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const Contour& contour = contours.at(0);
  const double k = 12.0;
  const Calibration calibration = Calibration::uniform(k);
  KernelMeasureParams p;
  EXPECT_EQ(p.boundary, BoundaryModel::subpixel);
  const KernelMeasure m = measure_kernel(frame, contour, cv::countNonZero(frame > 114), p, calibration);
  EXPECT_NEAR(m.length_mm * k, 2 * a, 0.1);
  EXPECT_NEAR(m.width_mm * k, 2 * b, 0.2);
  // Ramanujan's perimeter of the ellipse.
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  EXPECT_NEAR(m.perimeter_mm * k, CV_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))), 0.5);
  p.definition = LengthDefinition::rotating_calipers;
  EXPECT_NEAR(measure_kernel(frame, contour, 0, p, calibration).length_mm * k, 2 * a, 0.1);
  p.boundary = BoundaryModel::pixel_squares;
  const KernelMeasure squares = measure_kernel(frame, contour, 0, p, calibration);
  EXPECT_EQ(squares.length_mm, measure_kernel(contour, 0, p, calibration).length_mm);
  EXPECT_GT(squares.length_mm * k, 2 * a + 0.3);
}

TEST(KernelMeasure, CornerSideLinesCoverAtMostHalfAMillimetre) {
  // restore_corners' side lines: 6 points down to 11 px/mm (0.5 mm at 12),
  // round(0.5 mm x scale) below, never fewer than 4 nor more than asked for.
  EXPECT_EQ(corner_side_points_at(12.0, 6, 0.5), 6);
  EXPECT_EQ(corner_side_points_at(20.0, 6, 0.5), 6);
  EXPECT_EQ(corner_side_points_at(11.0, 6, 0.5), 6);  // round(5.5) = 6
  EXPECT_EQ(corner_side_points_at(10.0, 6, 0.5), 5);
  EXPECT_EQ(corner_side_points_at(8.0, 6, 0.5), 4);
  EXPECT_EQ(corner_side_points_at(4.0, 6, 0.5), 4);
  EXPECT_EQ(corner_side_points_at(8.0, 6, 0.0), 6);  // off
  EXPECT_EQ(corner_side_points_at(8.0, 10, 1.0), 8);
  EXPECT_EQ(corner_side_points_at(40.0, 10, 1.0), 10);
}

TEST(KernelMeasure, CornerSideLinesFollowTheCalibratedScale) {
  // An anti-aliased kernel piece cut square (a straight break), measured on
  // the sub-pixel boundary: at 12 px/mm the default is exactly the fixed
  // 6-point side lines; at 8 px/mm (uniform, or a fitted calibration of that
  // scale) exactly 4-point ones.
  cv::Mat frame(90, 90, CV_8UC1, cv::Scalar(14));
  std::vector<cv::Point> piece;
  for (int i = 0; i <= 60; ++i) {
    const double t = 2.1 + (2 * CV_PI - 4.2) * i / 60.0;
    piece.emplace_back(cvRound(16 * (45.3 + 21.6 * std::cos(t) * 0.8 - 11.2 * std::sin(t) * 0.6)),
                       cvRound(16 * (44.6 + 21.6 * std::cos(t) * 0.6 + 11.2 * std::sin(t) * 0.8)));
  }
  cv::fillPoly(frame, std::vector<std::vector<cv::Point>>{piece}, cv::Scalar(185), cv::LINE_AA, 4);
  std::vector<Contour> contours;
  cv::findContours(frame > 99, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(contours.size(), 1u);
  const Contour& c = contours[0];
  const double area = cv::countNonZero(frame > 99);
  KernelMeasureParams scaled, fixed;
  fixed.corner_side_max_mm = 0.0;
  scaled.pixels_per_mm = fixed.pixels_per_mm = 12.0;
  EXPECT_EQ(measure_kernel(frame, c, area, scaled).length_mm, measure_kernel(frame, c, area, fixed).length_mm);
  scaled.pixels_per_mm = fixed.pixels_per_mm = 8.0;
  fixed.edge.corner_side_points = 4;
  EXPECT_EQ(measure_kernel(frame, c, area, scaled).length_mm, measure_kernel(frame, c, area, fixed).length_mm);
  EXPECT_EQ(measure_kernel(frame, c, area, scaled, rotated_anisotropic(0.3, 0.125, 0.125)).length_mm,
            measure_kernel(frame, c, area, fixed, rotated_anisotropic(0.3, 0.125, 0.125)).length_mm);
}
