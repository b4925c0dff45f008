#include "enclosing_box.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "convex_hull.h"

namespace rice {

namespace {

// Convex hull of points (convex_hull.h), its vertices the double points.
std::vector<cv::Point2d> hull_of(const std::vector<cv::Point2d>& points) {
  if (points.size() < 3) return points;
  const std::vector<int> indices = convex_hull_indices(points);
  std::vector<cv::Point2d> hull;
  hull.reserve(indices.size());
  for (int i : indices) hull.push_back(points[static_cast<size_t>(i)]);
  return hull.empty() ? std::vector<cv::Point2d>{points[0]} : hull;
}

}  // namespace

std::vector<cv::Point2d> pixel_square_hull(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("pixel_square_hull: contour is empty");
  return cell_hull(pixel_square_points(contour));
}

std::vector<cv::Point2d> cell_hull(const PlaneOutline& outline) {
  if (outline.points.empty()) throw std::invalid_argument("cell_hull: the outline has no point");
  // The hull of the cells is the hull of the point hull's vertices' corners.
  const std::vector<cv::Point2d> point_hull = hull_of(outline.points);
  const cv::Point2d half_x(0.5 * outline.cell(0, 0), 0.5 * outline.cell(1, 0));
  const cv::Point2d half_y(0.5 * outline.cell(0, 1), 0.5 * outline.cell(1, 1));
  if (half_x == cv::Point2d() && half_y == cv::Point2d()) return point_hull;
  std::vector<cv::Point2d> corners;
  corners.reserve(4 * point_hull.size());
  for (const cv::Point2d& c : point_hull) {
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0}) corners.push_back(c + sx * half_x + sy * half_y);
  }
  return hull_of(corners);
}

LengthMeasure rotating_calipers(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("rotating_calipers: contour is empty");
  return rotating_calipers(pixel_square_points(contour));
}

LengthMeasure rotating_calipers(const PlaneOutline& outline) {
  return hull_diameter(cell_hull(outline));
}

LengthMeasure hull_diameter(const std::vector<cv::Point2d>& hull_in) {
  if (hull_in.empty()) throw std::invalid_argument("hull_diameter: the hull has no vertex");
  LengthMeasure m;
  m.end0 = m.end1 = hull_in[0];
  const size_t h = hull_in.size();
  if (h < 4) {  // every pair
    double best = 0.0;
    for (size_t i = 0; i < h; ++i)
      for (size_t j = i + 1; j < h; ++j) {
        const cv::Point2d d = hull_in[j] - hull_in[i];
        const double d2 = d.x * d.x + d.y * d.y;
        if (d2 > best) {
          best = d2;
          m.end0 = hull_in[i];
          m.end1 = hull_in[j];
        }
      }
    m.length = std::sqrt(best);
    return m;
  }
  // Counter-clockwise (positive shoelace area) for the sweep.
  double twice_area = 0.0;
  for (size_t i = 0; i < h; ++i) {
    const cv::Point2d& p = hull_in[i];
    const cv::Point2d& q = hull_in[i + 1 < h ? i + 1 : 0];
    twice_area += p.x * q.y - q.x * p.y;
  }
  // Vertex k of the sweep (k < 3 h: j runs at most one turn past i), counter-clockwise.
  const bool forwards = twice_area >= 0.0;
  const auto vertex = [h, forwards](size_t k) {
    const size_t turn = k < h ? k : k < 2 * h ? k - h : k - 2 * h;
    return forwards ? turn : h - 1 - turn;
  };
  const auto at = [&](size_t k) -> const cv::Point2d& { return hull_in[vertex(k)]; };
  // The rotating calipers (Shamos): for each edge (i, i + 1) the vertex j
  // farthest from its line, found by advancing j while the triangle on the
  // edge grows; the diameter is between an antipodal pair, and every pair
  // the sweep meets is compared (both ends of the edge with j and j + 1, so
  // that parallel edges lose no pair).
  double best = -1.0;
  size_t best_a = 0, best_b = 0;
  const auto consider = [&](size_t a, size_t b) {
    const cv::Point2d d = at(b) - at(a);
    const double d2 = d.x * d.x + d.y * d.y;
    size_t lo = vertex(a), hi = vertex(b);
    if (lo > hi) std::swap(lo, hi);
    // The largest distance; among equal ones the first pair (lo, hi) in index
    // order, as a comparison of every pair would give.
    if (d2 > best || (d2 == best && std::make_pair(lo, hi) < std::make_pair(best_a, best_b))) {
      best = d2;
      best_a = lo;
      best_b = hi;
    }
  };
  const auto cross = [&](size_t i, size_t j) {  // (edge i -> i + 1) x (edge j -> j + 1)
    const cv::Point2d e = at(i + 1) - at(i), f = at(j + 1) - at(j);
    return e.x * f.y - e.y * f.x;
  };
  size_t j = 1;
  for (size_t i = 0; i < h; ++i) {
    size_t steps = 0;  // at most one full turn, whatever the rounding
    while (j + 2 < 3 * h && cross(i, j) > 0.0 && steps++ < h) ++j;
    consider(i, j);
    consider(i + 1, j);
    consider(i, j + 1);
    consider(i + 1, j + 1);
  }
  m.length = std::sqrt(best);
  m.end0 = hull_in[best_a];
  m.end1 = hull_in[best_b];
  return m;
}

LengthMeasure bounding_box(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("bounding_box: contour is empty");
  return bounding_box(pixel_square_points(contour));
}

LengthMeasure bounding_box(const PlaneOutline& outline) {
  if (outline.points.empty()) throw std::invalid_argument("bounding_box: the outline has no point");
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min, x_max = -x_min, y_max = -x_min;
  for (const cv::Point2d& p : outline.points) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  }
  // The cells' extents along the plane's axes (1 for pixel squares).
  const double width = x_max - x_min + outline.cell_extent_along(cv::Point2d(1, 0));
  const double height = y_max - y_min + outline.cell_extent_along(cv::Point2d(0, 1));
  const cv::Point2d centre(0.5 * (x_min + x_max), 0.5 * (y_min + y_max));
  LengthMeasure m;
  if (width >= height) {
    m.length = width;
    m.end0 = centre - cv::Point2d(0.5 * width, 0.0);
    m.end1 = centre + cv::Point2d(0.5 * width, 0.0);
  } else {
    m.length = height;
    m.end0 = centre - cv::Point2d(0.0, 0.5 * height);
    m.end1 = centre + cv::Point2d(0.0, 0.5 * height);
  }
  return m;
}

LengthMeasure minimum_bounding_box(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("minimum_bounding_box: contour is empty");
  return minimum_bounding_box(pixel_square_points(contour));
}

LengthMeasure minimum_bounding_box(const PlaneOutline& outline) {
  const std::vector<cv::Point2d> hull = cell_hull(outline);
  // The minimum-area rectangle has a side on a hull edge (Freeman and
  // Shapira 1975): try each edge's direction, in double precision.
  double best_area = std::numeric_limits<double>::infinity();
  LengthMeasure m;
  m.end0 = m.end1 = hull[0];
  for (size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2d e = hull[(i + 1) % hull.size()] - hull[i];
    const double norm = std::hypot(e.x, e.y);
    if (norm == 0.0) continue;
    const cv::Point2d u = e / norm, v(-u.y, u.x);
    double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min, v_min = u_min, v_max = -u_min;
    for (const cv::Point2d& p : hull) {
      const cv::Point2d r = p - hull[0];
      const double a = r.dot(u), b = r.dot(v);
      u_min = std::min(u_min, a);
      u_max = std::max(u_max, a);
      v_min = std::min(v_min, b);
      v_max = std::max(v_max, b);
    }
    const double area = (u_max - u_min) * (v_max - v_min);
    if (area >= best_area) continue;
    best_area = area;
    const cv::Point2d centre = hull[0] + 0.5 * (u_min + u_max) * u + 0.5 * (v_min + v_max) * v;
    const bool along_u = u_max - u_min >= v_max - v_min;
    m.length = along_u ? u_max - u_min : v_max - v_min;
    const cv::Point2d along = along_u ? u : v;
    m.end0 = centre - 0.5 * m.length * along;
    m.end1 = centre + 0.5 * m.length * along;
  }
  return m;
}

}  // namespace rice
