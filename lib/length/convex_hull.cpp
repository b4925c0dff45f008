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

// > 0 where o -> a -> b turns counter-clockwise.
inline double turn(const cv::Point2d& o, const cv::Point2d& a, const cv::Point2d& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Sorts the indices in (x, y, index) order. They come from an outline in
// order, so they are nearly sorted already (one side of it, from one end to
// the other): an insertion sort, which gives up for std::sort once it has
// moved more than a few times as many entries as there are.
void sort_nearly_sorted(std::vector<int>& v, const ByXYIndex& less) {
  if (v.size() > 1 && less(v.back(), v.front())) std::reverse(v.begin(), v.end());
  size_t budget = 4 * v.size() + 64;
  for (size_t i = 1; i < v.size(); ++i) {
    const int x = v[i];
    size_t j = i;
    for (; j > 0 && less(x, v[j - 1]); --j) v[j] = v[j - 1];
    v[j] = x;
    const size_t moved = i - j;
    if (moved > budget) {
      std::sort(v.begin(), v.end(), less);
      return;
    }
    budget -= moved;
  }
}

// Andrew's monotone chain from first over the sorted between to last (all
// indices into p; between taken backwards if asked), each point that does not
// turn counter-clockwise dropped; appends the chain without last to out.
// A point that turns clockwise between its two neighbours in the sequence
// lies beyond the segment joining two points of the set,
// so it is no vertex of the chain: such points are dropped first, in one pass
// without branches (most of a noisy outline's points; the chain's own drops,
// which the machine cannot predict, become few).
void monotone_chain(const std::vector<cv::Point2d>& p, int first, const std::vector<int>& between, bool backwards,
                    int last, std::vector<int>& sequence, std::vector<int>& out) {
  const size_t m = between.size();
  sequence.resize(m + 2);
  sequence[0] = first;
  for (size_t i = 0; i < m; ++i) sequence[i + 1] = between[backwards ? m - 1 - i : i];
  sequence[m + 1] = last;
  // Compacted in place: the write at kept <= i leaves sequence[i - 1] (or
  // puts the same value there) and sequence[i + 1] as they were. Only points
  // strictly beyond are dropped here (a repeated point, level with its
  // neighbour, is left to the chain).
  size_t kept = 1;
  for (size_t i = 1; i <= m; ++i) {
    const int v = sequence[i];
    const double bend = turn(p[sequence[i - 1]], p[v], p[sequence[i + 1]]);
    sequence[kept] = v;
    kept += bend >= 0.0;
  }
  sequence[kept++] = last;
  const size_t base = out.size();
  for (size_t i = 0; i < kept; ++i) {
    const int v = sequence[i];
    while (out.size() >= base + 2 && turn(p[out[out.size() - 2]], p[out.back()], p[v]) <= 0.0) out.pop_back();
    out.push_back(v);
  }
  out.pop_back();
}

}  // namespace

std::vector<int> convex_hull_indices(const std::vector<cv::Point2d>& points) {
  const size_t n = points.size();
  if (n == 0) return {};
  const ByXYIndex less{points};
  // The first and the last point in (x, y, index) order: the two ends of both chains.
  int left = 0, right = 0;
  bool finite = true;
  for (size_t i = 0; i < n; ++i) {
    const int v = static_cast<int>(i);
    finite &= std::isfinite(points[i].x) & std::isfinite(points[i].y);
    if (less(v, left)) left = v;
    if (!less(v, right)) right = v;
  }
  if (!finite) throw std::invalid_argument("convex_hull_indices: a point is not finite");
  if (points[static_cast<size_t>(left)] == points[static_cast<size_t>(right)]) return {0};  // one point, repeated
  // Scratch space, kept between calls (one set per thread).
  struct Scratch {
    std::vector<int> below, above, sequence, chain;
  };
  thread_local Scratch scratch;
  std::vector<int>& below = scratch.below;
  std::vector<int>& above = scratch.above;
  below.clear();
  above.clear();
  // The points right of the line from left to right can only be on the lower
  // chain, those left of it only on the upper one; those on it on neither.
  // Taken round the outline from the left end.
  const cv::Point2d& l = points[static_cast<size_t>(left)];
  const cv::Point2d& r = points[static_cast<size_t>(right)];
  for (size_t k = 0, i = static_cast<size_t>(left); k < n; ++k, i = i + 1 < n ? i + 1 : 0) {
    const double side = turn(l, r, points[i]);
    if (side < 0.0) below.push_back(static_cast<int>(i));
    else if (side > 0.0) above.push_back(static_cast<int>(i));
  }
  sort_nearly_sorted(below, less);
  sort_nearly_sorted(above, less);
  // Counter-clockwise: the lower chain left to right, then the upper chain right to left.
  std::vector<int>& hull = scratch.chain;
  hull.clear();
  monotone_chain(points, left, below, false, right, scratch.sequence, hull);
  const size_t lower = hull.size();  // hull[lower] is the right end
  monotone_chain(points, right, above, true, left, scratch.sequence, hull);
  const size_t k = hull.size();
  std::vector<int> indices(k);
  if (k < 3) {
    // Two distinct points (or a line of them): cv::convexHull gives the last in (x, y) order first.
    indices = {right, left};
    return indices;
  }
  // Start at the last point in (x, y, index) order, where cv::convexHull's upper chains begin ...
  for (size_t i = 0; i < k; ++i) indices[i] = hull[(lower + i) % k];
  // ... or, where the indices run round the hull in one direction, at the smallest (ascending) or largest (descending).
  size_t ascents = 0, smallest = 0, largest = 0;
  for (size_t i = 0; i < k; ++i) {
    ascents += indices[i] < indices[i + 1 < k ? i + 1 : 0];
    if (indices[i] < indices[smallest]) smallest = i;
    if (indices[i] > indices[largest]) largest = i;
  }
  if (ascents == k - 1)
    std::rotate(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(smallest), indices.end());
  else if (ascents == 1)
    std::rotate(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(largest), indices.end());
  return indices;
}

}  // namespace rice
