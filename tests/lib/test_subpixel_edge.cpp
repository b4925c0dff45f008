#include "length/subpixel_edge.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include "core/math_constants.h"

using namespace rice;

namespace {

using rice::kPi;

// Whether point q lies inside the closed polygon (crossing rule).
bool inside(const std::vector<cv::Point2d>& polygon, cv::Point2d q) {
  bool in = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const cv::Point2d a = polygon[i], b = polygon[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

// A frame showing a polygon (image pixels; pixel (x, y) covers [x - 1/2, x +
// 1/2] x [y - 1/2, y + 1/2]) as an area-sampled sensor does: each pixel is
// background + coverage x (foreground - background), the coverage counted on
// a 16 x 16 grid of sub-samples.
cv::Mat render_polygon(cv::Size size, const std::vector<cv::Point2d>& polygon, double background, double foreground) {
  constexpr int kSub = 16;
  cv::Rect2d box = cv::boundingRect(std::vector<cv::Point2f>(polygon.begin(), polygon.end()));
  cv::Mat frame(size, CV_32F, cv::Scalar(background));
  const int y0 = std::max(0, static_cast<int>(box.y) - 2), y1 = std::min(size.height, static_cast<int>(box.br().y) + 3);
  const int x0 = std::max(0, static_cast<int>(box.x) - 2), x1 = std::min(size.width, static_cast<int>(box.br().x) + 3);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      int count = 0;
      for (int j = 0; j < kSub; ++j)
        for (int i = 0; i < kSub; ++i)
          count += inside(polygon, cv::Point2d(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub)) ? 1 : 0;
      frame.at<float>(y, x) = static_cast<float>(background + (foreground - background) * count / (kSub * kSub));
    }
  }
  return frame;
}

cv::Mat to_8bit(const cv::Mat& frame) {
  cv::Mat out;
  frame.convertTo(out, CV_8UC1);
  return out;
}

Contour segmented_contour(const cv::Mat& frame8, int threshold) {
  cv::Mat binary = frame8 > threshold;
  std::vector<Contour> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[best].size()) best = i;
  return contours.at(best);
}

std::vector<cv::Point2d> circle_polygon(cv::Point2d c, double r, int n = 180) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(c.x + r * std::cos(2 * kPi * i / n), c.y + r * std::sin(2 * kPi * i / n));
  return p;
}

std::vector<cv::Point2d> rectangle_polygon(cv::Point2d c, double length, double width, double angle) {
  const cv::Point2d u(std::cos(angle), std::sin(angle)), v(-std::sin(angle), std::cos(angle));
  return {c - 0.5 * length * u - 0.5 * width * v, c + 0.5 * length * u - 0.5 * width * v,
          c + 0.5 * length * u + 0.5 * width * v, c - 0.5 * length * u + 0.5 * width * v};
}

double feret(const std::vector<cv::Point2d>& pts) {
  double best = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j) best = std::max(best, cv::norm(pts[i] - pts[j]));
  return best;
}

}  // namespace

TEST(SubpixelEdge, PointsOfADiscLieOnItsCircle) {
  // Both locators put the points of an area-sampled disc on its circle: the
  // half-contrast crossing within 0.12 px (linear interpolation between pixel
  // samples errs by up to e / (e + 1/2) - e < 0.09 px for an edge e px from a
  // pixel centre, plus the circle's curvature across a pixel), the area
  // locator within 0.1 px (0.02 px rms on straight edges).
  const cv::Point2d centre(40.3, 37.8);
  const double radius = 20.4;
  const cv::Mat frame = to_8bit(render_polygon(cv::Size(80, 80), circle_polygon(centre, radius), 20, 220));
  // Segmented off half contrast: the edge found does not depend on the threshold.
  const Contour contour = segmented_contour(frame, 60);
  for (const EdgeLocator locator : {EdgeLocator::half_contrast, EdgeLocator::area}) {
    SubpixelEdgeParams params;
    params.locator = locator;
    params.restore_corners = false;
    const std::vector<cv::Point2d> edge = refine_boundary_to_edge(frame, contour, params);
    ASSERT_EQ(edge.size(), contour.size());
    double sum = 0, worst = 0;
    for (const cv::Point2d& p : edge) {
      const double e = cv::norm(p - centre) - radius;
      sum += e;
      worst = std::max(worst, std::abs(e));
    }
    EXPECT_LT(worst, locator == EdgeLocator::area ? 0.1 : 0.12);
    EXPECT_NEAR(sum / edge.size(), 0.0, 0.03);
  }
}

TEST(SubpixelEdge, SixteenBitFrameGivesTheSamePoints) {
  const std::vector<cv::Point2d> disc = circle_polygon(cv::Point2d(30.6, 31.2), 15.0);
  const cv::Mat frame8 = to_8bit(render_polygon(cv::Size(64, 64), disc, 20, 220));
  cv::Mat frame16;
  frame8.convertTo(frame16, CV_16UC1, 257.0);
  const Contour contour = segmented_contour(frame8, 120);
  const std::vector<cv::Point2d> a = refine_boundary_to_edge(frame8, contour);
  const std::vector<cv::Point2d> b = refine_boundary_to_edge(frame16, contour);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(cv::norm(a[i] - b[i]), 0.0, 1e-9);
}

TEST(SubpixelEdge, CornersOfARotatedRectangleAreRestored) {
  // 60 x 24 px at 17 degrees: the Feret diameter is the diagonal. The
  // half-contrast contour cuts each corner by about 0.29 px on its bisector;
  // the restored corners give the diagonal back.
  const double length = 60.0, width = 24.0;
  const std::vector<cv::Point2d> rectangle = rectangle_polygon(cv::Point2d(50.2, 40.7), length, width, 17 * kPi / 180);
  const cv::Mat frame = to_8bit(render_polygon(cv::Size(100, 80), rectangle, 20, 220));
  const Contour contour = segmented_contour(frame, 120);
  SubpixelEdgeParams plain;
  plain.restore_corners = false;
  const double diagonal = std::hypot(length, width);
  SubpixelEdgeParams corners;
  corners.restore_corners = true;
  const double cut = feret(refine_boundary_to_edge(frame, contour, plain)) - diagonal;
  const double restored = feret(refine_boundary_to_edge(frame, contour, corners)) - diagonal;
  EXPECT_LT(cut, -0.2);  // two cut corners
  // Each restored corner carries the side lines' error: the area locator's
  // mean offset (0.015 px) over sin 45 deg and the lines' slope error
  // extrapolated over the gap (about 0.03 px): 0.15 px for both ends.
  EXPECT_NEAR(restored, 0.0, 0.15);
}

TEST(SubpixelEdge, RoundEndsAreNotSharpened) {
  // A disc has no corner: restoring corners must not move any point outwards.
  const cv::Point2d centre(30.5, 30.5);
  for (const double radius : {4.0, 6.0, 10.0, 20.0}) {
    const cv::Mat frame = to_8bit(render_polygon(cv::Size(64, 64), circle_polygon(centre, radius), 20, 220));
    const Contour contour = segmented_contour(frame, 120);
    SubpixelEdgeParams plain, corners;
    plain.restore_corners = false;
    corners.restore_corners = true;
    const std::vector<cv::Point2d> a = refine_boundary_to_edge(frame, contour, plain);
    const std::vector<cv::Point2d> b = refine_boundary_to_edge(frame, contour, corners);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(cv::norm(a[i] - b[i]), 0.0, 1e-12) << "radius " << radius;
  }
}

namespace {

// A broken kernel's outline reduced to straight sides: 54 x 24 px, one end
// cut square, the other slanted by 35 degrees, which leaves a 55-degree corner.
std::vector<cv::Point2d> slanted_break_polygon(cv::Point2d c, double angle) {
  const double run = 24.0 * std::tan(35.0 * kPi / 180.0);
  const std::vector<cv::Point2d> local = {{-27.0, -12.0}, {27.0 - run, -12.0}, {27.0, 12.0}, {-27.0, 12.0}};
  std::vector<cv::Point2d> p;
  for (const cv::Point2d& q : local)
    p.emplace_back(c.x + std::cos(angle) * q.x - std::sin(angle) * q.y, c.y + std::sin(angle) * q.x + std::cos(angle) * q.y);
  return p;
}

// A 50 x 20 px rectangle whose corners are arcs of radius r (a kernel's blunt
// but not sharp end); its Feret length is the distance between opposite arc
// centres plus 2 r.
std::vector<cv::Point2d> rounded_rectangle_polygon(cv::Point2d c, double r, double angle, double& feret_length) {
  const double hl = 25.0 - r, hw = 10.0 - r;
  const cv::Point2d centres[4] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  std::vector<cv::Point2d> p;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i <= 24; ++i) {
      const double t = (k + i / 24.0) * kPi / 2;
      const cv::Point2d q = centres[k] + r * cv::Point2d(std::cos(t), std::sin(t));
      p.emplace_back(c.x + std::cos(angle) * q.x - std::sin(angle) * q.y, c.y + std::sin(angle) * q.x + std::cos(angle) * q.y);
    }
  }
  feret_length = 2.0 * std::hypot(hl, hw) + 2.0 * r;
  return p;
}

}  // namespace

TEST(SubpixelEdge, ASharpSlantedBreakIsReadToItsCorner) {
  // The exact Feret length runs from the square end's far corner to the
  // 55-degree corner. The area-sampled edge cuts both corners (the acute one
  // by about 0.8 px along the length, rice-eval corners); the restored corners
  // give the exact length back on average.
  double plain_sum = 0.0, restored_sum = 0.0;
  const int placements = 12;
  for (int k = 0; k < placements; ++k) {
    const double angle = 2.0 * kPi * (k + 0.37) / placements;
    const std::vector<cv::Point2d> polygon = slanted_break_polygon(cv::Point2d(45.3 + 0.07 * k, 44.6 + 0.05 * k), angle);
    const cv::Mat frame = to_8bit(render_polygon(cv::Size(90, 90), polygon, 14, 185));
    const Contour contour = segmented_contour(frame, 99);
    SubpixelEdgeParams plain, corners;
    plain.restore_corners = false;
    corners.restore_corners = true;
    const double exact = feret(polygon);
    plain_sum += feret(refine_boundary_to_edge(frame, contour, plain)) - exact;
    restored_sum += feret(refine_boundary_to_edge(frame, contour, corners)) - exact;
  }
  EXPECT_LT(plain_sum / placements, -0.6);
  EXPECT_NEAR(restored_sum / placements, 0.0, 0.25);
}

TEST(SubpixelEdge, CornersRoundedByMoreThanAPixelAreNotSharpened) {
  // Round tips of radius 3 px meet straight sides: the side lines' crossing
  // lies 1.2 px beyond the arc of a right angle, more than a sharp corner's
  // rounding (0.5 px / sin 45 deg), so the boundary is not extended past the
  // outline: the Feret length stays as read without restoration, which is
  // the exact one within the locator's error.
  for (int k = 0; k < 6; ++k) {
    double exact = 0.0;
    const std::vector<cv::Point2d> polygon =
        rounded_rectangle_polygon(cv::Point2d(40.4, 30.3), 3.0, kPi * (k + 0.21) / 6, exact);
    const cv::Mat frame = to_8bit(render_polygon(cv::Size(80, 60), polygon, 14, 185));
    const Contour contour = segmented_contour(frame, 99);
    SubpixelEdgeParams plain, corners;
    plain.restore_corners = false;
    corners.restore_corners = true;
    const double as_read = feret(refine_boundary_to_edge(frame, contour, plain));
    EXPECT_NEAR(as_read, exact, 0.15) << k;
    EXPECT_NEAR(feret(refine_boundary_to_edge(frame, contour, corners)), as_read, 1e-9) << k;
  }
}

namespace {

// A kernel's end cut off square: the ellipse of semi-axes a, b (px) kept
// where its major-axis coordinate is at most cut (a straight break meeting
// the curved sides), rotated by angle about c; 400 vertices along the arc.
std::vector<cv::Point2d> cut_ellipse_polygon(cv::Point2d c, double a, double b, double cut, double angle) {
  const double t0 = std::acos(cut / a);
  std::vector<cv::Point2d> p;
  for (int i = 0; i <= 400; ++i) {
    const double t = t0 + (2 * kPi - 2 * t0) * i / 400.0;
    const cv::Point2d q(a * std::cos(t), b * std::sin(t));
    p.emplace_back(c.x + std::cos(angle) * q.x - std::sin(angle) * q.y, c.y + std::sin(angle) * q.x + std::cos(angle) * q.y);
  }
  return p;
}

}  // namespace

TEST(SubpixelEdge, ShorterSideLinesRestoreABreakOnCurvedSides) {
  // The quarter of a kernel's length next to its tip, cut square, at 8 px/mm:
  // kernels of 5.4 x 2.8 mm and 4.45 x 2.83 mm (the Arborio and Karacadag
  // medians, docs/real-kernels.md). The break's corners join its straight
  // edge to sides that curve within a millimetre. Side lines of 6 points
  // (0.75 mm here) reach round the curve, fail the straightness test and
  // leave both corners cut; 4 points (0.5 mm, what 6 cover at 12 px/mm:
  // KernelMeasureParams::corner_side_max_mm) find them. Exact Feret length:
  // the polygon's own.
  const double shapes[2][2] = {{21.6, 11.2}, {17.8, 11.3}};
  for (const auto& shape : shapes) {
    double six_sum = 0.0, four_sum = 0.0;
    const int placements = 12;
    for (int k = 0; k < placements; ++k) {
      const double angle = 2.0 * kPi * (k + 0.37) / placements;
      const std::vector<cv::Point2d> polygon =
          cut_ellipse_polygon(cv::Point2d(45.3 + 0.07 * k, 44.6 + 0.05 * k), shape[0], shape[1], -0.5 * shape[0], angle);
      const cv::Mat frame = to_8bit(render_polygon(cv::Size(90, 90), polygon, 14, 185));
      const Contour contour = segmented_contour(frame, 99);
      SubpixelEdgeParams six, four;
      four.corner_side_points = 4;
      const double exact = feret(polygon);
      six_sum += feret(refine_boundary_to_edge(frame, contour, six)) - exact;
      four_sum += feret(refine_boundary_to_edge(frame, contour, four)) - exact;
    }
    const double six_error = six_sum / placements, four_error = four_sum / placements;
    EXPECT_LT(six_error, -0.35) << shape[0];  // corners left cut
    EXPECT_LT(std::abs(four_error), std::abs(six_error) - 0.25) << shape[0];
  }
}

TEST(SubpixelEdge, RejectsBadInput) {
  const cv::Mat frame = cv::Mat::zeros(10, 10, CV_8UC1);
  const Contour c{{2, 2}, {3, 2}, {3, 3}};
  EXPECT_THROW(refine_boundary_to_edge(frame, Contour{}), std::invalid_argument);
  EXPECT_THROW(refine_boundary_to_edge(cv::Mat::zeros(10, 10, CV_32FC1), c), std::invalid_argument);
  SubpixelEdgeParams p;
  p.sample_step_px = 0.0;
  EXPECT_THROW(refine_boundary_to_edge(frame, c, p), std::invalid_argument);
  p = SubpixelEdgeParams{};
  p.corner_max_rounding_px = 0.0;
  EXPECT_THROW(refine_boundary_to_edge(frame, c, p), std::invalid_argument);
}
