#include "convex_hull.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace rice {

namespace {

// The (x, y, index) order: a strict total order on the input.
struct ByXYIndex {
  const std::vector<cv::Point2d>& p;
  bool operator()(int a, int b) const {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    return a < b;
  }
};

// Indices of points in (x, y, index) order. Bucket b holds the points with
// floor((x - x_min) * scale) == b; that value never decreases as x grows
// (subtraction and multiplication by a positive number round monotonically),
// so the buckets in turn, each sorted, are the whole set sorted.
void sort_by_x(const std::vector<cv::Point2d>& points, std::vector<int>& order) {
  const size_t n = points.size();
  order.resize(n);
  double x_min = points[0].x, x_max = points[0].x;
  for (const cv::Point2d& p : points) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
  }
  const ByXYIndex less{points};
  const double range = x_max - x_min;
  if (!(range > 0.0) || !std::isfinite(range)) {
    for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), less);
    return;
  }
  const double scale = static_cast<double>(n) / range;
  thread_local std::vector<int> bucket_of, start;
  bucket_of.resize(n);
  start.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const size_t b = std::min(static_cast<size_t>((points[i].x - x_min) * scale), n - 1);
    bucket_of[i] = static_cast<int>(b);
    ++start[b + 1];
  }
  for (size_t b = 0; b < n; ++b) start[b + 1] += start[b];
  thread_local std::vector<int> fill;
  fill.assign(start.begin(), start.end() - 1);
  for (size_t i = 0; i < n; ++i) order[static_cast<size_t>(fill[static_cast<size_t>(bucket_of[i])]++)] = static_cast<int>(i);
  constexpr int kInsertionLimit = 16;  // larger buckets (clustered x) take std::sort
  for (size_t b = 0; b < n; ++b) {
    int* first = order.data() + start[b];
    int* last = order.data() + start[b + 1];
    if (last - first <= 1) continue;
    if (last - first > kInsertionLimit) {
      std::sort(first, last, less);
      continue;
    }
    for (int* i = first + 1; i < last; ++i) {  // input order within a bucket: the index breaks ties
      const int v = *i;
      int* j = i;
      for (; j > first && less(v, *(j - 1)); --j) *j = *(j - 1);
      *j = v;
    }
  }
}

// > 0 where o -> a -> b turns counter-clockwise.
double turn(const cv::Point2d& o, const cv::Point2d& a, const cv::Point2d& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

std::vector<int> convex_hull_indices(const std::vector<cv::Point2d>& points) {
  const size_t n = points.size();
  if (n == 0) return {};
  for (const cv::Point2d& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("convex_hull_indices: a point is not finite");
  thread_local std::vector<int> order;
  sort_by_x(points, order);
  // Andrew's monotone chain: the lower hull left to right, then the upper
  // hull right to left, each dropping points that do not turn counter-clockwise.
  std::vector<int> hull(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    const int v = order[i];
    while (k >= 2 && turn(points[hull[k - 2]], points[hull[k - 1]], points[v]) <= 0.0) --k;
    // A repeat of the last vertex (a duplicate point) is not kept twice.
    if (k >= 1 && points[hull[k - 1]] == points[v]) {
      hull[k - 1] = v;  // the later one in (x, y, index) order, as the chain's last point is
      continue;
    }
    hull[k++] = v;
  }
  const size_t lower = k;  // hull[lower - 1] is the last point in (x, y, index) order
  for (size_t i = n - 1; i-- > 0;) {
    const int v = order[i];
    while (k > lower && turn(points[hull[k - 2]], points[hull[k - 1]], points[v]) <= 0.0) --k;
    if (points[hull[k - 1]] == points[v]) continue;
    hull[k++] = v;
  }
  if (k > 1 && points[hull[k - 1]] == points[hull[0]]) --k;  // the upper chain ends where the lower began
  hull.resize(k);
  if (k < 3) {
    // One or two distinct points: cv::convexHull gives them from the last in (x, y) order.
    if (k == 2) std::swap(hull[0], hull[1]);
    return hull;
  }
  // Start at the last point in (x, y, index) order, where cv::convexHull's upper chains begin ...
  std::rotate(hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(lower - 1), hull.end());
  // ... or, where the indices run round the hull in one direction, at the smallest (ascending) or largest (descending).
  size_t ascents = 0, smallest = 0, largest = 0;
  for (size_t i = 0; i < k; ++i) {
    ascents += hull[i] < hull[(i + 1) % k];
    if (hull[i] < hull[smallest]) smallest = i;
    if (hull[i] > hull[largest]) largest = i;
  }
  if (ascents == k - 1)
    std::rotate(hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(smallest), hull.end());
  else if (ascents == 1)
    std::rotate(hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(largest), hull.end());
  return hull;
}

}  // namespace rice
