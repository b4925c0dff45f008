#include "length/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

using namespace rice;

namespace {

// cv::convexHull's indices on float copies of the points (exact here: every
// coordinate below is a multiple of 1/64 well within float's range).
std::vector<int> opencv_hull(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2f> f;
  for (const cv::Point2d& p : points) f.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  std::vector<int> indices;
  cv::convexHull(f, indices, false, false);
  return indices;
}

double on_grid(double v) { return std::round(v * 64.0) / 64.0; }

// A closed outline traced in order, as the chain's boundaries are: a noisy
// ellipse (a kernel) of n points, starting at a given angle, either way round.
std::vector<cv::Point2d> traced_outline(std::mt19937& rng, int n, bool counter_clockwise) {
  std::uniform_real_distribution<double> noise(-0.4, 0.4), start(0.0, 2 * CV_PI), size(20.0, 60.0);
  const double a = size(rng), b = a / 3.0, t0 = start(rng), tilt = start(rng);
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (counter_clockwise ? 1 : -1) * 2 * CV_PI * i / n;
    const double x = (a + noise(rng)) * std::cos(t), y = (b + noise(rng)) * std::sin(t);
    p.emplace_back(on_grid(300 + x * std::cos(tilt) - y * std::sin(tilt)),
                   on_grid(200 + x * std::sin(tilt) + y * std::cos(tilt)));
  }
  return p;
}

double twice_area(const std::vector<cv::Point2d>& p, const std::vector<int>& h) {
  double s = 0.0;
  for (size_t i = 0; i < h.size(); ++i) {
    const cv::Point2d& a = p[h[i]];
    const cv::Point2d& b = p[h[(i + 1) % h.size()]];
    s += a.x * b.y - b.x * a.y;
  }
  return s;
}

}  // namespace

TEST(ConvexHull, TracedOutlinesGiveOpenCvsVerticesInOpenCvsOrder) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<cv::Point2d> p = traced_outline(rng, 60 + trial, trial % 2 == 0);
    EXPECT_EQ(convex_hull_indices(p), opencv_hull(p)) << "trial " << trial;
  }
}

TEST(ConvexHull, ScatteredPointsGiveOpenCvsVertices) {
  // No order to the points: the start rule falls back to the last point in (x, y) order.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<cv::Point2d> p;
    for (int i = 0; i < 5 + trial; ++i) p.emplace_back(on_grid(u(rng)), on_grid(u(rng)));
    EXPECT_EQ(convex_hull_indices(p), opencv_hull(p)) << "trial " << trial;
  }
}

TEST(ConvexHull, EveryPointInsideOrOnTheHullWhichTurnsCounterClockwise) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cv::Point2d> p;
    for (int i = 0; i < 300; ++i) p.emplace_back(g(rng), 0.2 * g(rng));
    const std::vector<int> h = convex_hull_indices(p);
    ASSERT_GE(h.size(), 3u);
    EXPECT_GT(twice_area(p, h), 0.0);
    for (size_t i = 0; i < h.size(); ++i) {
      const cv::Point2d& a = p[h[i]];
      const cv::Point2d& b = p[h[(i + 1) % h.size()]];
      const double edge = std::hypot(b.x - a.x, b.y - a.y);
      for (const cv::Point2d& q : p)  // left of (or on) every edge, to rounding
        EXPECT_GE(((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / edge, -1e-9);
    }
  }
}

TEST(ConvexHull, DropsCollinearAndRepeatedPoints) {
  // A square with points along its sides and its corners repeated.
  std::vector<cv::Point2d> p;
  for (int i = 0; i <= 4; ++i) {
    p.emplace_back(i, 0);
    p.emplace_back(4, i);
    p.emplace_back(4 - i, 4);
    p.emplace_back(0, 4 - i);
  }
  p.emplace_back(2, 2);
  const std::vector<int> h = convex_hull_indices(p);
  ASSERT_EQ(h.size(), 4u);
  std::vector<cv::Point2d> corners;
  for (int i : h) corners.push_back(p[i]);
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(4, 0), cv::Point2d(4, 4), cv::Point2d(0, 4)})
    EXPECT_EQ(std::count(corners.begin(), corners.end(), c), 1) << c;
  EXPECT_GT(twice_area(p, h), 0.0);
}

TEST(ConvexHull, FewPointsAndBadInput) {
  EXPECT_TRUE(convex_hull_indices({}).empty());
  EXPECT_EQ(convex_hull_indices({{1, 2}}), std::vector<int>({0}));
  EXPECT_EQ(convex_hull_indices({{1, 2}, {1, 2}, {1, 2}}).size(), 1u);
  // Two distinct points (or a line of them): the two ends, the last in (x, y) order first.
  EXPECT_EQ(convex_hull_indices({{0, 0}, {3, 3}}), std::vector<int>({1, 0}));
  EXPECT_EQ(convex_hull_indices({{0, 0}, {1, 1}, {2, 2}, {3, 3}}), std::vector<int>({3, 0}));
  EXPECT_THROW(convex_hull_indices({{0, 0}, {NAN, 1}, {2, 0}}), std::invalid_argument);
  EXPECT_THROW(convex_hull_indices({{0, 0}, {INFINITY, 1}, {2, 0}}), std::invalid_argument);
}

TEST(ConvexHull, ClusteredXStillSorts) {
  // Most points in one column (a bucket beyond the insertion sort's limit), a few far off.
  std::vector<cv::Point2d> p;
  for (int i = 0; i < 100; ++i) p.emplace_back(5.0 + 1e-9 * (i % 7), i);
  p.emplace_back(0, 50);
  p.emplace_back(1000, 50);
  const std::vector<int> h = convex_hull_indices(p);
  EXPECT_EQ(h, opencv_hull(p));
}
