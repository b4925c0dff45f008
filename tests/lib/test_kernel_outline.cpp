#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sim/kernel_outline.h"
#include "core/math_constants.h"

namespace {

using rice::sim::broken_outline;
using rice::sim::convex_hull;
using rice::sim::feret_measure;
using rice::sim::FragmentSpec;
using rice::sim::head_outline;
using rice::sim::Outline;
using rice::sim::polygon_area;
using rice::sim::polygon_centroid;

using rice::kPi;

Outline rectangle(double w, double h, double angle, cv::Point2d offset) {
  Outline r = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  for (auto& p : r) {
    p = cv::Point2d(std::cos(angle) * p.x - std::sin(angle) * p.y,
                    std::sin(angle) * p.x + std::cos(angle) * p.y) +
        offset;
  }
  return r;
}

Outline ellipse(double a, double b, int n) {
  Outline e;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    e.emplace_back(a * std::cos(t), b * std::sin(t));
  }
  return e;
}

// Chord of the polygon along the vertical line x = x0: max y - min y of the
// edge crossings.
double chord_at(const Outline& polygon, double x0) {
  double lo = 1e300;
  double hi = -1e300;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const cv::Point2d& a = polygon[i];
    const cv::Point2d& b = polygon[(i + 1) % polygon.size()];
    if ((a.x - x0) * (b.x - x0) > 0.0 || a.x == b.x) continue;
    const double y = a.y + (x0 - a.x) / (b.x - a.x) * (b.y - a.y);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi - lo;
}

// Interior angle (degrees) of a convex polygon at vertex i, between the
// directions to the outline points an arc length `reach` away on both sides:
// insensitive to the vertex spacing.
double interior_angle_deg(const Outline& polygon, int i, double reach) {
  const int n = static_cast<int>(polygon.size());
  const cv::Point2d corner = polygon[static_cast<size_t>(i)];
  auto walk = [&](int step) {
    double travelled = 0.0;
    int k = i;
    cv::Point2d at = corner;
    for (int guard = 0; guard < n; ++guard) {
      const int next = ((k + step) % n + n) % n;
      const cv::Point2d to = polygon[static_cast<size_t>(next)];
      const double edge = cv::norm(to - at);
      if (travelled + edge >= reach) return at + (reach - travelled) / edge * (to - at);
      travelled += edge;
      at = to;
      k = next;
    }
    return at;
  };
  const cv::Point2d forward = walk(1) - corner;
  const cv::Point2d backward = walk(-1) - corner;
  const double cosine = forward.dot(backward) / (cv::norm(forward) * cv::norm(backward));
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / kPi;
}

// Largest distance of a vertex from the boundary of the convex hull: the
// depth of the deepest concavity.
double max_depth_inside_hull(const Outline& polygon) {
  const auto hull = convex_hull(polygon);
  double deepest = 0.0;
  for (const auto& p : polygon) {
    double depth = 1e300;
    for (size_t i = 0; i < hull.size(); ++i) {
      const cv::Point2d& a = hull[i];
      const cv::Point2d& b = hull[(i + 1) % hull.size()];
      depth = std::min(depth, (b - a).cross(p - a) / cv::norm(b - a));
    }
    deepest = std::max(deepest, depth);
  }
  return deepest;
}

TEST(FeretMeasure, RectangleLengthIsItsDiagonal) {
  // 4 x 3 rectangle: diagonal 5; the width across the diagonal is twice the
  // distance of the other corners from it, 2 * (4 * 3) / 5 = 4.8.
  const Outline r = rectangle(4.0, 3.0, 0.3, {10.0, -7.0});
  const auto f = feret_measure(r);
  EXPECT_NEAR(f.length, 5.0, 1e-12);
  EXPECT_NEAR(f.width, 4.8, 1e-12);
  EXPECT_NEAR(cv::norm(f.end1 - f.end0), 5.0, 1e-12);
}

TEST(FeretMeasure, EllipseLengthAndWidthAreItsAxes) {
  // Vertices at t = 0, pi/2, pi, 3pi/2 are the ends of the axes: 2a and 2b
  // exactly, at any rotation.
  Outline e = ellipse(3.0, 1.0, 360);
  const auto f = feret_measure(e);
  EXPECT_NEAR(f.length, 6.0, 1e-12);
  EXPECT_NEAR(f.width, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(std::sin(f.angle_rad)), 0.0, 1e-12);
  for (auto& p : e)
    p = cv::Point2d(std::cos(1.0) * p.x - std::sin(1.0) * p.y,
                    std::sin(1.0) * p.x + std::cos(1.0) * p.y);
  const auto g = feret_measure(e);
  EXPECT_NEAR(g.length, 6.0, 1e-12);
  EXPECT_NEAR(g.width, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(std::sin(g.angle_rad - 1.0)), 0.0, 1e-12);
}

TEST(FeretMeasure, MatchesBruteForceMaxPairwiseDistance) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cv::Point2d> points;
    const int n = 3 + trial % 40;
    for (int i = 0; i < n; ++i) points.emplace_back(3.0 * u(rng), u(rng));
    double best = 0.0;
    for (const auto& a : points) {
      for (const auto& b : points) best = std::max(best, cv::norm(a - b));
    }
    EXPECT_NEAR(feret_measure(points).length, best, 1e-12) << "trial " << trial;
  }
}

TEST(FeretMeasure, DegenerateInputs) {
  EXPECT_EQ(feret_measure({}).length, 0.0);
  EXPECT_EQ(feret_measure({{1.0, 2.0}}).length, 0.0);
  const auto f = feret_measure({{0.0, 0.0}, {3.0, 4.0}, {0.0, 0.0}});
  EXPECT_NEAR(f.length, 5.0, 1e-12);
  EXPECT_NEAR(f.width, 0.0, 1e-12);
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const std::vector<cv::Point2d> points = {{0, 0}, {1, 0}, {2, 0}, {2, 2},    {1, 1},
                                           {0, 2}, {0, 1}, {2, 2}, {0.5, 1.5}};
  const auto hull = convex_hull(points);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(polygon_area(hull), 4.0, 1e-12);
}

TEST(ConvexHull, IsCounterClockwiseAndMadeOfTheExactInputPoints) {
  // Points a float copy cannot tell apart from their neighbours' exact values.
  std::vector<cv::Point2d> points;
  for (int i = 0; i < 40; ++i) {
    const double t = 2 * kPi * i / 40;
    points.push_back({1000.123456789 + 3 * std::cos(t), 700.987654321 + 2 * std::sin(t)});
  }
  points.push_back({1000.1, 700.9});  // interior
  const auto hull = convex_hull(points);
  ASSERT_EQ(hull.size(), 40u);
  double twice_signed_area = 0.0;
  for (size_t i = 0, j = hull.size() - 1; i < hull.size(); j = i++)
    twice_signed_area += hull[j].x * hull[i].y - hull[i].x * hull[j].y;
  EXPECT_GT(twice_signed_area, 0.0);  // counter-clockwise with y up
  for (const auto& h : hull) EXPECT_NE(std::find(points.begin(), points.end(), h), points.end());
}

TEST(PolygonArea, KnownShapesEitherOrientation) {
  Outline r = rectangle(4.0, 3.0, 0.7, {2.0, 5.0});
  EXPECT_NEAR(polygon_area(r), 12.0, 1e-12);
  std::reverse(r.begin(), r.end());
  EXPECT_NEAR(polygon_area(r), 12.0, 1e-12);
  EXPECT_NEAR(polygon_area({{0, 0}, {4, 0}, {0, 3}}), 6.0, 1e-12);
  // Regular n-gon inscribed in the unit circle: n/2 sin(2 pi / n).
  EXPECT_NEAR(polygon_area(ellipse(1.0, 1.0, 12)), 6.0 * std::sin(2.0 * kPi / 12.0), 1e-12);
}

TEST(PolygonCentroid, LShapeFromItsTwoRectangles) {
  // [0,2]x[0,1] (area 2, centre (1, 0.5)) plus [0,1]x[1,3] (area 2, centre
  // (0.5, 2)): centroid (0.75, 1.25).
  const Outline l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_NEAR(polygon_area(l), 4.0, 1e-12);
  const cv::Point2d c = polygon_centroid(l);
  EXPECT_NEAR(c.x, 0.75, 1e-12);
  EXPECT_NEAR(c.y, 1.25, 1e-12);
  const cv::Point2d t = polygon_centroid({{1000, 1000}, {1003, 1000}, {1000, 1006}});
  EXPECT_NEAR(t.x, 1001.0, 1e-9);
  EXPECT_NEAR(t.y, 1002.0, 1e-9);
}

TEST(HeadOutline, HasRequestedFeretLengthAndWidthAlongX) {
  for (const auto& [length, width] :
       {std::pair{6.6, 2.0}, std::pair{5.5, 2.8}, std::pair{7.3, 1.7}, std::pair{1.0, 0.9}}) {
    const Outline h = head_outline(length, width);
    const auto f = feret_measure(h);
    EXPECT_NEAR(f.length, length, 1e-9);
    EXPECT_NEAR(f.width, width, 1e-9);
    EXPECT_NEAR(std::sin(f.angle_rad), 0.0, 1e-9);
    const cv::Point2d c = polygon_centroid(h);
    EXPECT_NEAR(c.x, 0.0, 1e-12);
    EXPECT_NEAR(c.y, 0.0, 1e-12);
  }
}

TEST(HeadOutline, IsConvexSmoothAndCounterClockwise) {
  const Outline h = head_outline(6.6, 2.0);
  const size_t n = h.size();
  EXPECT_EQ(n, 240u);
  double signed_twice_area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d& a = h[(i + n - 1) % n];
    const cv::Point2d& b = h[i];
    const cv::Point2d& c = h[(i + 1) % n];
    EXPECT_GT((b - a).cross(c - b), 0.0) << "vertex " << i;
    signed_twice_area += b.cross(c);
    // Smooth: over 0.08 mm on either side the outline turns by less than 35
    // degrees even at the tips (radius about 0.35 mm: 2 * 0.08 / 0.35 rad).
    EXPECT_GT(interior_angle_deg(h, static_cast<int>(i), 0.08), 145.0) << "vertex " << i;
  }
  EXPECT_GT(signed_twice_area, 0.0);
  EXPECT_NEAR(polygon_area(convex_hull(h)), polygon_area(h), 1e-12);
}

TEST(HeadOutline, IsNotAnEllipse) {
  const double length = 6.6;
  const double width = 2.0;
  const Outline h = head_outline(length, width);
  // An ellipse fills pi/4 = 0.785 of its L x W box; the straighter sides of
  // the superellipse profile (exponents 2.3 and 2.8, against 2) fill more.
  const double fill = polygon_area(h) / (length * width);
  EXPECT_GT(fill - kPi / 4.0, 0.01);
  // Ends: at 80 % of the half length the profile sqrt(1 - 0.8^p) is 0.682 of
  // the half width at the blunt end (p = 2.8), 0.634 at the germ end
  // (p = 2.3): the blunt end is about 7 % wider there.
  double x_min = 1e9;
  double x_max = -1e9;
  for (const auto& p : h) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
  }
  const double mid = 0.5 * (x_min + x_max);
  const double blunt = chord_at(h, mid + 0.4 * length);
  const double germ = chord_at(h, mid - 0.4 * length);
  EXPECT_GT(blunt / germ, 1.04);
  // The germ end is the more pointed one, so the centroid sits towards the blunt end.
  EXPECT_GT(mid, -0.1);
  EXPECT_LT(mid, -0.01);
}

TEST(HeadOutline, RejectsInvalidDimensions) {
  EXPECT_THROW(head_outline(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(head_outline(2.0, 3.0), std::invalid_argument);
  EXPECT_THROW(head_outline(6.6, -1.0), std::invalid_argument);
  rice::sim::HeadShape pointed;
  pointed.germ_end_exponent = 1.0;
  EXPECT_THROW(head_outline(6.6, 2.0, pointed), std::invalid_argument);
}

TEST(BrokenOutline, FragmentHasRequestedFeretLength) {
  std::mt19937_64 rng(11);
  for (double fraction : {0.25, 0.4, 0.5, 0.6, 0.74}) {
    for (double share : {0.0, 1.0, 0.3}) {
      if (share > 0.0 && share < 1.0 && fraction < 0.5) continue;  // middle pieces are long
      FragmentSpec spec;
      spec.length_fraction = fraction;
      spec.germ_side_share = share;
      spec.germ_cut_tilt_rad = 0.3;
      spec.blunt_cut_tilt_rad = -0.2;
      spec.cut_roughness_mm = 0.03;
      const auto fragment = broken_outline(6.6, 2.0, spec, rng);
      EXPECT_NEAR(feret_measure(fragment.outline).length, fraction * 6.6, 1e-9)
          << "fraction " << fraction << " share " << share;
      const cv::Point2d c = polygon_centroid(fragment.outline);
      EXPECT_NEAR(cv::norm(c), 0.0, 1e-12);
      // Smaller than the kernel it came from.
      EXPECT_LT(polygon_area(fragment.outline), polygon_area(head_outline(6.6, 2.0)));
    }
  }
}

TEST(BrokenOutline, CutEndsHaveSharpCornersAndNoNotches) {
  std::mt19937_64 rng(3);
  for (double tilt_deg : {0.0, 20.0, -20.0}) {
    for (double share : {0.0, 1.0, 0.5}) {
      FragmentSpec spec;
      spec.length_fraction = 0.55;
      spec.germ_side_share = share;
      spec.germ_cut_tilt_rad = tilt_deg * kPi / 180.0;
      spec.blunt_cut_tilt_rad = -tilt_deg * kPi / 180.0;
      spec.cut_roughness_mm = 0.04;
      const auto fragment = broken_outline(6.6, 2.0, spec, rng);
      const size_t cuts = (share == 0.0 || share == 1.0) ? 1 : 2;
      ASSERT_EQ(fragment.cut_corners.size(), 2 * cuts);
      for (int corner : fragment.cut_corners) {
        // A cut across the axis meets the nearly parallel sides at 90 degrees
        // +- the tilt; a rounded end would be near 180 over the same reach.
        const double angle = interior_angle_deg(fragment.outline, corner, 0.08);
        EXPECT_LT(angle, 125.0) << "tilt " << tilt_deg << " share " << share;
        EXPECT_GT(angle, 55.0) << "tilt " << tilt_deg << " share " << share;
      }
      // No notches: no vertex lies deeper inside the convex hull than the
      // jagged surface's two amplitudes (0.08 mm, under a pixel at 12 px/mm).
      EXPECT_LT(max_depth_inside_hull(fragment.outline), 2.0 * spec.cut_roughness_mm + 1e-12);
    }
  }
}

TEST(BrokenOutline, WithoutRoughnessIsDeterministicAndLeavesRngAlone) {
  FragmentSpec spec;
  spec.length_fraction = 0.5;
  std::mt19937_64 rng(9);
  std::mt19937_64 untouched(9);
  const auto a = broken_outline(6.6, 2.0, spec, rng);
  EXPECT_EQ(rng(), untouched());
  const auto b = broken_outline(6.6, 2.0, spec, rng);
  ASSERT_EQ(a.outline.size(), b.outline.size());
  for (size_t i = 0; i < a.outline.size(); ++i) EXPECT_EQ(a.outline[i], b.outline[i]);
}

TEST(BrokenOutline, RejectsInvalidSpec) {
  std::mt19937_64 rng(1);
  FragmentSpec spec;
  spec.length_fraction = 0.0;
  EXPECT_THROW(broken_outline(6.6, 2.0, spec, rng), std::invalid_argument);
  spec.length_fraction = 1.0;
  EXPECT_THROW(broken_outline(6.6, 2.0, spec, rng), std::invalid_argument);
  spec.length_fraction = 0.5;
  spec.germ_side_share = 1.5;
  EXPECT_THROW(broken_outline(6.6, 2.0, spec, rng), std::invalid_argument);
  spec.germ_side_share = 1.0;
  spec.germ_cut_tilt_rad = 1.0;
  EXPECT_THROW(broken_outline(6.6, 2.0, spec, rng), std::invalid_argument);
}

}  // namespace
