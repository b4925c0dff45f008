#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "singles/lwc.h"
#include "core/math_constants.h"

namespace {

using rice::Contour;
using rice::detect_single;
using rice::LwcParams;
using rice::LwcResult;

using rice::kPi;
// A head kernel of 6.6 x 2 mm at the default 12 px/mm.
constexpr double kA = 39.6;
constexpr double kB = 12.0;
// Default limits in pixels: 8.2 mm and 2.7 mm at 12 px/mm.
constexpr double kMaxLengthPx = 8.2 * 12.0;  // 98.4
constexpr double kMaxWidthPx = 2.7 * 12.0;   // 32.4

struct Ellipse {
  double cx, cy, a, b, angle_deg;
};

// Pixels whose centres are inside any of the ellipses.
cv::Mat draw(cv::Size size, const std::vector<Ellipse>& ellipses) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  for (const Ellipse& e : ellipses) {
    const double c = std::cos(e.angle_deg * kPi / 180.0);
    const double s = std::sin(e.angle_deg * kPi / 180.0);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const double u = ((x - e.cx) * c + (y - e.cy) * s) / e.a;
        const double v = (-(x - e.cx) * s + (y - e.cy) * c) / e.b;
        if (u * u + v * v <= 1.0) mask.at<uint8_t>(y, x) = 255;
      }
    }
  }
  return mask;
}

// The outer contour of the single object of a binary image.
Contour only_contour(const cv::Mat& binary) {
  std::vector<Contour> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  EXPECT_EQ(contours.size(), 1u) << "the shape must be one connected object";
  return contours.empty() ? Contour{} : contours[0];
}

LwcResult detect(const cv::Mat& binary, const LwcParams& params = LwcParams{}, double pixels_per_mm = kB) {
  return detect_single(only_contour(binary), params, pixels_per_mm);
}

TEST(Lwc, SingleKernelAtAnyAngleIsSingleWithNoCorner) {
  for (double angle : {0.0, 15.0, 30.0, 45.0, 60.0, 90.0, 110.0, 135.0, 170.0}) {
    for (double shift : {0.0, 0.37}) {
      const cv::Mat binary = draw({160, 160}, {{80 + shift, 80 - shift, kA, kB, angle}});
      const LwcResult r = detect(binary);
      EXPECT_TRUE(r.single) << angle;
      EXPECT_EQ(r.corner_count, 0) << angle;
      EXPECT_FALSE(r.too_long) << angle;
      EXPECT_FALSE(r.too_wide) << angle;
      EXPECT_NEAR(r.length_px, 2 * kA, 1.5) << angle;
      EXPECT_NEAR(r.width_px, 2 * kB, 1.5) << angle;
    }
  }
}

TEST(Lwc, TwoKernelsSideBySideAreTooWideAndCornered) {
  // Parallel, 23 px apart across their axes (overlapping by 1 px): about
  // 2b + 23 = 47 px wide > 32.4 px; the notches where they meet are corners.
  for (double angle : {0.0, 40.0, 90.0}) {
    const double nx = -std::sin(angle * kPi / 180.0);
    const double ny = std::cos(angle * kPi / 180.0);
    const cv::Mat binary =
        draw({200, 200}, {{100 - 11.5 * nx, 100 - 11.5 * ny, kA, kB, angle},
                          {100 + 11.5 * nx, 100 + 11.5 * ny, kA, kB, angle}});
    const LwcResult r = detect(binary);
    EXPECT_FALSE(r.single) << angle;
    EXPECT_TRUE(r.too_wide) << angle << " width " << r.width_px;
    EXPECT_GT(r.width_px, kMaxWidthPx) << angle;
    EXPECT_GT(r.corner_count, 0) << angle;
  }
}

TEST(Lwc, TwoKernelsEndToEndAreTooLong) {
  // Along one axis, tips overlapping by 1.2 px: about 2 * 2a - 1.2 = 157 px > 98.4 px.
  for (double angle : {0.0, 35.0}) {
    const double ux = std::cos(angle * kPi / 180.0);
    const double uy = std::sin(angle * kPi / 180.0);
    const double half = kA - 0.6;
    const cv::Mat binary = draw({260, 260}, {{130 - half * ux, 130 - half * uy, kA, kB, angle},
                                             {130 + half * ux, 130 + half * uy, kA, kB, angle}});
    const LwcResult r = detect(binary);
    EXPECT_FALSE(r.single) << angle;
    EXPECT_TRUE(r.too_long) << angle;
    EXPECT_GT(r.length_px, kMaxLengthPx) << angle;
    EXPECT_NEAR(r.length_px, 4 * kA - 1.2, 2.0) << angle;
  }
}

TEST(Lwc, KernelsCrossingInAnXHaveCorners) {
  // Two kernels crossing at 20 to 60 degrees: the notches between the arms on
  // the sharp side are concave with an interior angle of 300 to 340 degrees,
  // so the window at the notch's perimeter pixel is covered far above 75 %.
  for (double half_angle : {10.0, 20.0, 30.0}) {
    for (double rotation : {0.0, 20.0, 33.0}) {
      const cv::Mat binary = draw({200, 200}, {{100, 100, kA, kB, rotation + half_angle},
                                               {100, 100, kA, kB, rotation - half_angle}});
      const LwcResult r = detect(binary);
      EXPECT_FALSE(r.single) << half_angle << " " << rotation;
      EXPECT_GT(r.corner_count, 0) << half_angle << " " << rotation;
    }
  }
}

TEST(Lwc, PerpendicularCrossIsTooWide) {
  // At 90 degrees each notch is only a right angle, which is marginal for the
  // corner test (see RightAngledNotchIsACorner: 37/49 = 0.755 on a pixel-exact
  // notch, less where the kernels' sides curve away); the width catches it:
  // about 2a cos 45 + 2b sin 45 = 73 px across either diagonal > 32.4 px.
  for (double rotation : {0.0, 20.0, 33.0}) {
    const cv::Mat binary = draw({200, 200}, {{100, 100, kA, kB, rotation + 45},
                                             {100, 100, kA, kB, rotation - 45}});
    const LwcResult r = detect(binary);
    EXPECT_FALSE(r.single) << rotation;
    EXPECT_TRUE(r.too_wide) << rotation;
  }
}

TEST(Lwc, LShapedTouchingPairHasACorner) {
  // A horizontal kernel and a vertical one whose top end overlaps its right
  // end: the inside of the L is a concave junction.
  const cv::Mat binary = draw({220, 220}, {{80, 80, kA, kB, 0.0}, {80 + kA - kB, 80 + kA - 6, kA, kB, 90.0}});
  const LwcResult r = detect(binary);
  EXPECT_FALSE(r.single);
  EXPECT_GT(r.corner_count, 0);
}

TEST(Lwc, BrokenFragmentCutByAStraightLineIsSingle) {
  // A kernel cut across (the cut edge's corners are convex, 90 degrees or
  // less inside, so their windows are at most about half covered) and one cut
  // obliquely.
  struct Cut {
    double nx, ny, offset;  // keep pixels with nx * (x - 80) + ny * (y - 80) <= offset
  };
  for (double angle : {0.0, 30.0, 75.0}) {
    const double c = std::cos(angle * kPi / 180.0);
    const double s = std::sin(angle * kPi / 180.0);
    for (Cut cut : {Cut{c, s, 5.0}, Cut{c, s, -15.0}, Cut{std::cos((angle + 40) * kPi / 180.0),
                                                           std::sin((angle + 40) * kPi / 180.0), 0.0}}) {
      cv::Mat binary = draw({160, 160}, {{80, 80, kA, kB, angle}});
      for (int y = 0; y < binary.rows; ++y) {
        for (int x = 0; x < binary.cols; ++x) {
          if (cut.nx * (x - 80) + cut.ny * (y - 80) > cut.offset) binary.at<uint8_t>(y, x) = 0;
        }
      }
      const LwcResult r = detect(binary);
      EXPECT_TRUE(r.single) << "angle " << angle << " cut offset " << cut.offset;
      EXPECT_EQ(r.corner_count, 0) << "angle " << angle << " cut offset " << cut.offset;
      EXPECT_LT(r.length_px, 2 * kA) << "angle " << angle;
    }
  }
}

// ---- the corner window, hand-counted on rectangles ----

TEST(Lwc, RectangleEdgeWindowIsFourSeventhsCovered) {
  // A 60 x 20 rectangle: a perimeter pixel on a straight edge, at least 3 px
  // from the rectangle's corners, has its 7x7 window covered by its own row and
  // the 3 rows inside: 28 / 49 = 0.5714. Those pixels number 2 (60 - 6) +
  // 2 (20 - 6) = 136; every other perimeter pixel is covered less (a corner
  // pixel: 16 / 49). So the count switches between thresholds 0.57 and 0.572.
  cv::Mat binary = cv::Mat::zeros(60, 100, CV_8UC1);
  cv::rectangle(binary, cv::Rect(20, 20, 60, 20), cv::Scalar(255), cv::FILLED);
  LwcParams params;
  params.corner_threshold = 0.57;
  EXPECT_EQ(detect(binary, params).corner_count, 136);
  params.corner_threshold = 0.572;
  EXPECT_EQ(detect(binary, params).corner_count, 0);
  EXPECT_EQ(detect(binary).corner_count, 0);  // 0.75
}

TEST(Lwc, RightAngledNotchIsACorner) {
  // An L of a 30 x 10 bar (x 20..49, y 20..29) and a 10 x 20 leg (x 20..29,
  // y 30..49); background beyond the notch is x >= 30, y >= 30. The 8-connected
  // trace steps diagonally from (30, 29) to (29, 30), skipping (29, 29). The
  // window of (30, 29) spans x 27..33, y 26..32 and misses x 30..33 by
  // y 30..32, 4 x 3 = 12 pixels: 37 / 49 = 0.755 > 0.75; (29, 30) likewise.
  // One step further, (31, 29), misses 5 x 3 = 15: 34 / 49 = 0.69. So 2 corners.
  cv::Mat binary = cv::Mat::zeros(80, 80, CV_8UC1);
  cv::rectangle(binary, cv::Rect(20, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(binary, cv::Rect(20, 30, 10, 20), cv::Scalar(255), cv::FILLED);
  const LwcResult r = detect(binary);
  EXPECT_EQ(r.corner_count, 2);
  EXPECT_FALSE(r.single);
  // 0.755 just clears 0.75: at 0.76 the notch is no corner.
  LwcParams strict;
  strict.corner_threshold = 0.76;
  EXPECT_EQ(detect(binary, strict).corner_count, 0);
}

TEST(Lwc, LengthAndWidthLimitsAreStrictInequalities) {
  // A 60 x 20 px rectangle measures exactly 60 x 20. At 10 px/mm a 6.0 mm
  // limit is not exceeded, 5.9 mm is; likewise 2.0 and 1.9 mm across.
  cv::Mat binary = cv::Mat::zeros(60, 100, CV_8UC1);
  cv::rectangle(binary, cv::Rect(20, 20, 60, 20), cv::Scalar(255), cv::FILLED);
  LwcParams params;
  params.max_length_mm = 6.0;
  params.max_width_mm = 2.0;
  LwcResult r = detect(binary, params, 10.0);
  EXPECT_DOUBLE_EQ(r.length_px, 60.0);
  EXPECT_DOUBLE_EQ(r.width_px, 20.0);
  EXPECT_DOUBLE_EQ(r.length_mm, 6.0);
  EXPECT_DOUBLE_EQ(r.width_mm, 2.0);
  EXPECT_FALSE(r.too_long);
  EXPECT_FALSE(r.too_wide);
  EXPECT_TRUE(r.single);
  params.max_length_mm = 5.9;
  r = detect(binary, params, 10.0);
  EXPECT_TRUE(r.too_long);
  EXPECT_FALSE(r.single);
  params.max_length_mm = 6.0;
  params.max_width_mm = 1.9;
  r = detect(binary, params, 10.0);
  EXPECT_TRUE(r.too_wide);
  EXPECT_FALSE(r.single);
}

TEST(Lwc, SinglePixelAndThinLineDoNotCrash) {
  const LwcResult pixel = detect_single(Contour{{5, 5}}, LwcParams{}, kB);
  EXPECT_DOUBLE_EQ(pixel.length_px, 1.0);
  EXPECT_EQ(pixel.corner_count, 0);
  EXPECT_TRUE(pixel.single);
  cv::Mat binary = cv::Mat::zeros(40, 60, CV_8UC1);
  cv::line(binary, {5, 20}, {50, 20}, cv::Scalar(255));
  const LwcResult line = detect(binary);
  EXPECT_DOUBLE_EQ(line.length_px, 46.0);
  EXPECT_EQ(line.corner_count, 0);
}

TEST(Lwc, ContourOnTheImageBorderIsHandled) {
  // The local mask is padded, so windows at perimeter pixels on row 0 fit.
  cv::Mat binary = cv::Mat::zeros(40, 60, CV_8UC1);
  cv::rectangle(binary, cv::Rect(0, 0, 30, 10), cv::Scalar(255), cv::FILLED);
  const LwcResult r = detect(binary);
  EXPECT_DOUBLE_EQ(r.length_px, 30.0);
  EXPECT_EQ(r.corner_count, 0);
}

void expect_invalid(const LwcParams& params, const std::string& name) {
  try {
    detect_single(Contour{{5, 5}}, params, kB);
    ADD_FAILURE() << "expected std::invalid_argument for " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Lwc, RejectsInvalidParametersNamingThem) {
  LwcParams p;
  p.max_length_mm = 0.0;
  expect_invalid(p, "max_length_mm");
  p = {};
  p.max_width_mm = -1.0;
  expect_invalid(p, "max_width_mm");
  p = {};
  p.corner_threshold = 1.2;
  expect_invalid(p, "corner_threshold");
  p = {};
  p.corner_window = 6;
  expect_invalid(p, "corner_window");
  p = {};
  p.corner_window = -1;
  expect_invalid(p, "corner_window");
  EXPECT_THROW(rice::corner_window_at(0.0), std::invalid_argument);
  EXPECT_THROW(rice::corner_window_at(std::nan("")), std::invalid_argument);
  EXPECT_THROW(detect_single(Contour{{5, 5}}, LwcParams{}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(detect_single(Contour{{5, 5}}, LwcParams{}, 0.0), std::invalid_argument);
  EXPECT_THROW(detect_single(Contour{}, LwcParams{}, kB), std::invalid_argument);
}

}  // namespace

TEST(Lwc, MaxCornerCoverageIsTheLargestWindowShare) {
  // Straight-edged rectangle: 28 / 49 on its edges (see above); the L notch: 37 / 49.
  cv::Mat rectangle = cv::Mat::zeros(60, 100, CV_8UC1);
  cv::rectangle(rectangle, cv::Rect(20, 20, 60, 20), cv::Scalar(255), cv::FILLED);
  EXPECT_NEAR(detect(rectangle).max_corner_coverage, 28.0 / 49.0, 1e-12);
  cv::Mat l_shape = cv::Mat::zeros(80, 80, CV_8UC1);
  cv::rectangle(l_shape, cv::Rect(20, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(l_shape, cv::Rect(20, 30, 10, 20), cv::Scalar(255), cv::FILLED);
  EXPECT_NEAR(detect(l_shape).max_corner_coverage, 37.0 / 49.0, 1e-12);
}

// ---- the corner window and the scale ----

TEST(Lwc, CornerWindowIsTheThesisSevenPixelsUpTo12PxPerMmAndItsMillimetresAbove) {
  using rice::corner_window_at;
  for (double coarse : {2.0, 8.0, 11.9, 12.0, 13.7}) EXPECT_EQ(corner_window_at(coarse), 7) << coarse;
  // 7 px at 12 px/mm is 0.583 mm; the nearest odd size to it: 8 px from 13.714 px/mm rounds to 9.
  EXPECT_EQ(corner_window_at(13.72), 9);
  EXPECT_EQ(corner_window_at(16.0), 9);   // 9.33 px
  EXPECT_EQ(corner_window_at(18.0), 11);  // 10.5 px
  EXPECT_EQ(corner_window_at(20.0), 11);  // 11.67 px
  EXPECT_EQ(corner_window_at(22.0), 13);  // 12.83 px
  EXPECT_EQ(corner_window_at(1e6), 101);  // capped at ricesingles' largest window
  for (double scale = 1.0; scale < 200.0; scale += 0.37) EXPECT_EQ(corner_window_at(scale) % 2, 1) << scale;
}

TEST(Lwc, DefaultWindowIsSevenAt12PxPerMmAndFollowsTheObjectsScale) {
  // The L notch of RightAngledNotchIsACorner: at 12 px/mm the default is the explicit 7 x 7, value for value.
  cv::Mat l_shape = cv::Mat::zeros(80, 80, CV_8UC1);
  cv::rectangle(l_shape, cv::Rect(20, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(l_shape, cv::Rect(20, 30, 10, 20), cv::Scalar(255), cv::FILLED);
  LwcParams seven;
  seven.corner_window = 7;
  const LwcResult by_default = detect(l_shape), explicit_seven = detect(l_shape, seven);
  EXPECT_EQ(by_default.corner_window, 7);
  EXPECT_EQ(by_default.corner_count, explicit_seven.corner_count);
  EXPECT_DOUBLE_EQ(by_default.max_corner_coverage, explicit_seven.max_corner_coverage);
  // At 20 px/mm it is 11 x 11, the same as asking for 11.
  LwcParams eleven;
  eleven.corner_window = 11;
  const LwcResult fine = detect(l_shape, LwcParams{}, 20.0), explicit_eleven = detect(l_shape, eleven, 20.0);
  EXPECT_EQ(fine.corner_window, 11);
  EXPECT_EQ(fine.corner_count, explicit_eleven.corner_count);
  EXPECT_DOUBLE_EQ(fine.max_corner_coverage, explicit_eleven.max_corner_coverage);
  EXPECT_EQ(detect(l_shape, seven, 20.0).corner_window, 7);  // an explicit window is kept at any scale
}

TEST(Lwc, AtTwentyPxPerMmATwoPixelNickIsNoJunctionButCrossingKernelsStillAre) {
  // A 6.6 x 2 mm kernel at 20 px/mm with a nick one or two pixels wide and
  // two deep (0.1 mm) in the middle of its side: the 7 x 7 window, 0.35 mm
  // there, reads it as a junction (82 and 78 % covered); the default 11 x 11
  // (0.55 mm) sees a bay of 71 and 69 % and keeps the kernel single.
  constexpr double kScale = 20.0;
  for (int nick_width : {1, 2}) {
    // Drawn by cv::ellipse, whose top is a flat run at row 100 - 20.
    cv::Mat kernel = cv::Mat::zeros(200, 300, CV_8UC1);
    cv::ellipse(kernel, cv::Point(150, 100), cv::Size(66, 20), 0, 0, 360, cv::Scalar(255), cv::FILLED);
    ASSERT_EQ(kernel.at<uint8_t>(80, 150), 255);
    ASSERT_EQ(kernel.at<uint8_t>(79, 150), 0);
    cv::rectangle(kernel, cv::Rect(150 - nick_width / 2, 80, nick_width, 2), cv::Scalar(0), cv::FILLED);
    LwcParams seven;
    seven.corner_window = 7;
    const LwcResult small = detect(kernel, seven, kScale), by_default = detect(kernel, LwcParams{}, kScale);
    EXPECT_GT(small.corner_count, 0) << nick_width;
    EXPECT_FALSE(small.single) << nick_width;
    EXPECT_EQ(by_default.corner_count, 0) << nick_width << ": coverage " << by_default.max_corner_coverage;
    EXPECT_TRUE(by_default.single) << nick_width;
  }
  // Two kernels crossing (as KernelsCrossingInAnXHaveCorners, drawn at 20 px/mm) keep their corners.
  for (double half_angle : {10.0, 20.0, 30.0}) {
    const cv::Mat pair = draw({300, 300}, {{150, 150, 3.3 * kScale, 1.0 * kScale, 15.0 + half_angle},
                                           {150, 150, 3.3 * kScale, 1.0 * kScale, 15.0 - half_angle}});
    const LwcResult r = detect(pair, LwcParams{}, kScale);
    EXPECT_EQ(r.corner_window, 11);
    EXPECT_GT(r.corner_count, 0) << half_angle;
    EXPECT_FALSE(r.single) << half_angle;
  }
}
