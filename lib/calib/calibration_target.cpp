#include "calibration_target.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <opencv2/imgproc.hpp>
#include <unordered_map>
#include "core/math_constants.h"
#include "stats/median.h"

namespace rice {

namespace {

constexpr double kSizeRange = 2.0;  // dot areas within [median / 2, median * 2]

struct Dot {
  cv::Point2d centre;
  double area = 0;
  int node = -1;  // index into the lattice's nodes once indexed
};

// Dots bucketed on a square grid for nearest-dot queries.
class DotGrid {
 public:
  DotGrid(const std::vector<Dot>& dots, double cell) : dots_(dots), cell_(cell) {
    for (size_t k = 0; k < dots.size(); ++k)
      cells_[key(cell_of(dots[k].centre.x), cell_of(dots[k].centre.y))].push_back(static_cast<int>(k));
  }
  // Nearest dot within radius of p, or -1.
  int nearest(cv::Point2d p, double radius) const {
    const std::vector<int> one = nearest_n(p, radius, 1);
    return one.empty() ? -1 : one[0];
  }
  // Up to n nearest dots within radius, nearest first.
  std::vector<int> nearest_n(cv::Point2d p, double radius, size_t n) const {
    std::vector<std::pair<double, int>> found;
    const int x0 = cell_of(p.x - radius), x1 = cell_of(p.x + radius);
    const int y0 = cell_of(p.y - radius), y1 = cell_of(p.y + radius);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const auto it = cells_.find(key(cx, cy));
        if (it == cells_.end()) continue;
        for (int k : it->second) {
          const cv::Point2d d = dots_[static_cast<size_t>(k)].centre - p;
          if (d.dot(d) <= radius * radius) found.emplace_back(d.dot(d), k);
        }
      }
    std::sort(found.begin(), found.end());
    std::vector<int> out;
    for (size_t i = 0; i < found.size() && i < n; ++i) out.push_back(found[i].second);
    return out;
  }

 private:
  int cell_of(double v) const { return static_cast<int>(std::floor(v / cell_)); }
  static long long key(int x, int y) { return lattice_key({x, y}); }
  const std::vector<Dot>& dots_;
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

struct Node {
  cv::Point2i lattice;
  int dot;
  cv::Point2d e_col;  // local image vector from this node to the next column (+1, 0)
  cv::Point2d e_row;  // ... and to the next row (0, +1)
};

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c, d);
  return buffer;
}

// The seed: a dot whose four nearest neighbours form a cross of two roughly
// perpendicular, equally long vectors. Returns false when none of the dots
// nearest the centre has one.
bool find_seed(const std::vector<Dot>& dots, const DotGrid& grid, cv::Point2d centre, double search, int& seed,
               cv::Point2d& e_col, cv::Point2d& e_row) {
  std::vector<std::pair<double, int>> by_distance;
  for (size_t k = 0; k < dots.size(); ++k) {
    const cv::Point2d d = dots[k].centre - centre;
    by_distance.emplace_back(d.dot(d), static_cast<int>(k));
  }
  const size_t tries = std::min<size_t>(40, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<long>(tries), by_distance.end());
  for (size_t t = 0; t < tries; ++t) {
    const int candidate = by_distance[t].second;
    const cv::Point2d c = dots[static_cast<size_t>(candidate)].centre;
    std::vector<int> near = grid.nearest_n(c, search, 9);
    if (near.size() < 5) continue;
    std::vector<cv::Point2d> v;
    for (size_t k = 1; k < near.size(); ++k) v.push_back(dots[static_cast<size_t>(near[k])].centre - c);
    const double d0 = std::hypot(v[0].x, v[0].y);
    std::vector<cv::Point2d> four;
    for (const auto& w : v)
      if (std::hypot(w.x, w.y) < 1.25 * d0) four.push_back(w);
    if (four.size() != 4) continue;
    // e_col: the neighbour closest in direction to +x; e_row: the one closest
    // to +y (90 deg clockwise on screen, y down).
    auto pick = [&](cv::Point2d dir) {
      double best = -2;
      cv::Point2d out;
      for (const auto& w : four) {
        const double cosine = w.dot(dir) / std::hypot(w.x, w.y);
        if (cosine > best) best = cosine, out = w;
      }
      return out;
    };
    const cv::Point2d a = pick({1, 0});
    const cv::Point2d b = pick({-a.y, a.x});
    const double la = std::hypot(a.x, a.y), lb = std::hypot(b.x, b.y);
    const double cosine = a.dot(b) / (la * lb);
    bool opposite = true;  // the other two are -a and -b
    for (const auto& w : four)
      if (w != a && w != b) {
        const cv::Point2d s1 = w + a, s2 = w + b;
        if (std::min(std::hypot(s1.x, s1.y), std::hypot(s2.x, s2.y)) > 0.2 * la) opposite = false;
      }
    if (std::abs(cosine) > 0.2 || std::abs(la - lb) > 0.2 * la || !opposite) continue;
    seed = candidate;
    e_col = a;
    e_row = b;
    return true;
  }
  return false;
}

double hull_share(const std::vector<ControlPoint>& points, cv::Size size) {
  if (points.size() < 3) return 0.0;
  std::vector<cv::Point2f> p;
  for (const auto& c : points) p.emplace_back(static_cast<float>(c.image_px.x), static_cast<float>(c.image_px.y));
  std::vector<cv::Point2f> hull;
  cv::convexHull(p, hull);
  return cv::contourArea(hull) / (static_cast<double>(size.width) * size.height);
}

}  // namespace

std::string TargetDetection::summary() const {
  std::string s = format("%.0f blobs, %.0f round dots (dropped: %.0f dust, %.0f at the border, ", blobs, dots_found,
                         dots_dropped_dust, dots_dropped_border);
  s += format(
      "%.0f not round or of another size), %.0f control points on a "
      "lattice of %.0f columns x ",
      dots_dropped_shape, static_cast<double>(points.size()), columns);
  s += format("%.0f rows (%.0f dots off it), pitch %.2f px", rows, dots_off_lattice, pitch_px_estimate);
  s += format(", dot diameter %.2f px, %.0f %% of the view, ", dot_diameter_px_estimate, 100.0 * field_share);
  s += dark_dots ? "dark dots" : "bright dots";
  return s;
}

TargetDetection detect_target(const cv::Mat& gray, const TargetParams& params) {
  if (gray.empty() || (gray.type() != CV_8UC1 && gray.type() != CV_16UC1))
    throw std::invalid_argument(
        "detect_target: the image must be a non-empty "
        "CV_8UC1 or CV_16UC1 image");
  if (!(params.pitch_mm > 0) || !(params.dot_diameter_mm > 0) || params.dot_diameter_mm >= params.pitch_mm)
    throw std::invalid_argument("TargetParams: need 0 < dot_diameter_mm < pitch_mm");
  if (params.dust_area_px < 0 || params.min_lines < 2)
    throw std::invalid_argument("TargetParams: dust_area_px must be >= 0 and min_lines >= 2");

  TargetDetection result;
  result.image_size = gray.size();
  result.pitch_mm = params.pitch_mm;

  // Threshold on an 8-bit view (16-bit stretched to its range); the centroids
  // come from the binary components (§3.1.1: the mean coordinate of the
  // connected pixels), whatever the depth.
  cv::Mat gray8;
  if (gray.type() == CV_16UC1) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(gray, &lo, &hi);
    gray.convertTo(gray8, CV_8UC1, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  } else {
    gray8 = gray;
  }
  cv::Mat above;
  const double threshold = cv::threshold(gray8, above, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const bool background_bright = cv::countNonZero(above) * 2 > above.rows * above.cols;
  result.dark_dots =
      params.polarity == DotPolarity::automatic ? background_bright : params.polarity == DotPolarity::dark;
  cv::Mat binary;
  cv::threshold(gray8, binary, threshold, 255, result.dark_dots ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  std::vector<Dot> candidates;
  std::vector<double> axis_ratios;
  result.blobs = n - 1;
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    const cv::Rect box(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                       stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    if (area < params.dust_area_px) {
      ++result.dots_dropped_dust;
      continue;
    }
    if (box.x == 0 || box.y == 0 || box.x + box.width == gray.cols || box.y + box.height == gray.rows) {
      ++result.dots_dropped_border;
      continue;
    }
    const cv::Moments m = cv::moments(labels(box) == k, true);
    const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
    const double root = std::sqrt(std::max(0.0, (a - c) * (a - c) + 4 * b * b));
    const double major = 0.5 * (a + c + root), minor = 0.5 * (a + c - root);
    if (major <= 0 || std::sqrt(std::max(0.0, minor) / major) < params.min_axis_ratio) {
      ++result.dots_dropped_shape;
      continue;
    }
    candidates.push_back({cv::Point2d(centroids.at<double>(k, 0), centroids.at<double>(k, 1)), double(area), -1});
  }
  std::vector<double> areas;
  for (const auto& d : candidates) areas.push_back(d.area);
  const double median_area = median_of(areas);
  std::vector<Dot> dots;
  for (const auto& d : candidates) {
    if (d.area < median_area / kSizeRange || d.area > median_area * kSizeRange) {
      ++result.dots_dropped_shape;
      continue;
    }
    dots.push_back(d);
  }
  result.dots_found = static_cast<int>(dots.size());
  result.dot_diameter_px_estimate = 2.0 * std::sqrt(median_area / kPi);

  const std::string found = " Found: ";
  if (dots.size() < 5)
    throw TargetNotFound(
        "no calibration target in view: fewer than 5 round dots of one size." + found + result.summary(), result);

  const double expected_ratio = params.dot_diameter_mm / params.pitch_mm;
  const double pitch_guess = result.dot_diameter_px_estimate / expected_ratio;
  DotGrid grid(dots, std::max(4.0, pitch_guess));
  int seed = -1;
  cv::Point2d e_col, e_row;
  // Neighbours searched up to 3 pitches of the configured ratio away, so that
  // another pitch is seen (and reported) rather than missed.
  if (!find_seed(dots, grid, cv::Point2d(0.5 * (gray.cols - 1), 0.5 * (gray.rows - 1)), 3.0 * pitch_guess, seed, e_col,
                 e_row))
    throw TargetNotFound(
        "no calibration target in view: no dot near the "
        "centre has four neighbours on a square "
        "lattice." +
            found + result.summary(),
        result);

  const double seed_pitch = 0.5 * (std::hypot(e_col.x, e_col.y) + std::hypot(e_row.x, e_row.y));
  const double ratio = result.dot_diameter_px_estimate / seed_pitch;
  if (std::abs(ratio / expected_ratio - 1.0) > params.ratio_tolerance) {
    result.pitch_px_estimate = seed_pitch;
    throw TargetNotFound(format("a target of another pitch or dot size: the dots are %.2f px "
                                "across at a pitch of %.2f px (ratio "
                                "%.3f), but the configured target has %.3g",
                                result.dot_diameter_px_estimate, seed_pitch, ratio, params.dot_diameter_mm) +
                             format(" mm dots at %.3g mm pitch (ratio %.3f); set the target's "
                                    "pitch and dot diameter.",
                                    params.pitch_mm, expected_ratio) +
                             found + result.summary(),
                         result);
  }

  // Grow the lattice breadth first from the seed.
  std::vector<Node> nodes;
  std::unordered_map<long long, int> by_lattice;
  auto add_node = [&](cv::Point2i l, int dot, cv::Point2d ec, cv::Point2d er) {
    dots[static_cast<size_t>(dot)].node = static_cast<int>(nodes.size());
    by_lattice[lattice_key(l)] = static_cast<int>(nodes.size());
    nodes.push_back({l, dot, ec, er});
  };
  add_node({0, 0}, seed, e_col, e_row);
  const cv::Point2i steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (size_t q = 0; q < nodes.size(); ++q) {
    for (const auto& step : steps) {
      const Node here = nodes[q];  // copy: nodes grows below
      const cv::Point2d v = here.e_col * step.x + here.e_row * step.y;
      const double local_pitch = std::hypot(v.x, v.y);
      const cv::Point2d at = dots[static_cast<size_t>(here.dot)].centre;
      // One step, or two over a missing dot.
      for (int jump = 1; jump <= 2; ++jump) {
        const cv::Point2i l = here.lattice + step * jump;
        if (by_lattice.count(lattice_key(l))) break;
        const int k = grid.nearest(at + v * jump, params.search_radius_share * local_pitch);
        if (k < 0) continue;
        if (dots[static_cast<size_t>(k)].node >= 0) break;
        const cv::Point2d measured = (dots[static_cast<size_t>(k)].centre - at) * (1.0 / jump);
        cv::Point2d ec = here.e_col, er = here.e_row;
        if (step.x != 0)
          ec = measured * step.x;
        else
          er = measured * step.y;
        // The other vector from the new node's indexed neighbours across, when
        // there are any.
        const cv::Point2d p = dots[static_cast<size_t>(k)].centre;
        for (int s = -1; s <= 1; s += 2) {
          const cv::Point2i across = step.x != 0 ? cv::Point2i(l.x, l.y + s) : cv::Point2i(l.x + s, l.y);
          const auto it = by_lattice.find(lattice_key(across));
          if (it == by_lattice.end()) continue;
          const cv::Point2d w = (dots[static_cast<size_t>(nodes[static_cast<size_t>(it->second)].dot)].centre - p) * s;
          if (step.x != 0)
            er = w;
          else
            ec = w;
        }
        add_node(l, k, ec, er);
        break;
      }
    }
  }

  // Dots unlike their neighbours in area: something (dust) merged into them.
  std::vector<bool> dropped(nodes.size(), false);
  for (size_t q = 0; q < nodes.size(); ++q) {
    std::vector<double> near;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const auto it = by_lattice.find(lattice_key(nodes[q].lattice + cv::Point2i(dx, dy)));
        if (it != by_lattice.end())
          near.push_back(dots[static_cast<size_t>(nodes[static_cast<size_t>(it->second)].dot)].area);
      }
    if (near.size() < 3) continue;
    const double m = median_of(near);
    if (std::abs(dots[static_cast<size_t>(nodes[q].dot)].area - m) > params.max_area_deviation * m) dropped[q] = true;
  }
  for (size_t q = 0; q < nodes.size(); ++q)
    if (dropped[q]) {
      by_lattice.erase(lattice_key(nodes[q].lattice));
      ++result.dots_dropped_shape;
      --result.dots_found;
    }

  int min_c = 0, max_c = 0, min_r = 0, max_r = 0;
  std::vector<double> spacings;
  for (size_t q = 0; q < nodes.size(); ++q) {
    if (dropped[q]) continue;
    const Node& node = nodes[q];
    const Dot& d = dots[static_cast<size_t>(node.dot)];
    result.points.push_back({d.centre, node.lattice,
                             cv::Point2d(node.lattice.x * params.pitch_mm, node.lattice.y * params.pitch_mm), d.area});
    min_c = std::min(min_c, node.lattice.x), max_c = std::max(max_c, node.lattice.x);
    min_r = std::min(min_r, node.lattice.y), max_r = std::max(max_r, node.lattice.y);
    for (const auto& step : {cv::Point2i(1, 0), cv::Point2i(0, 1)}) {
      const auto it = by_lattice.find(lattice_key(node.lattice + step));
      if (it == by_lattice.end()) continue;
      const cv::Point2d w = dots[static_cast<size_t>(nodes[static_cast<size_t>(it->second)].dot)].centre - d.centre;
      spacings.push_back(std::hypot(w.x, w.y));
    }
  }
  result.columns = max_c - min_c + 1;
  result.rows = max_r - min_r + 1;
  result.pitch_px_estimate = median_of(spacings);
  result.dots_off_lattice = result.dots_found - static_cast<int>(result.points.size());
  result.field_share = hull_share(result.points, gray.size());

  if (result.points.size() < params.min_lattice_share * result.dots_found)
    throw TargetNotFound(format("no calibration target in view: only %.0f of "
                                "%.0f round dots lie on one lattice "
                                "(a scene, not a target?).",
                                static_cast<double>(result.points.size()), result.dots_found) +
                             found + result.summary(),
                         result);
  if (result.columns < params.min_lines || result.rows < params.min_lines)
    throw TargetNotFound(format("the lattice found is too small: %.0f columns "
                                "x %.0f rows, at least %.0f of each "
                                "needed.",
                                result.columns, result.rows, params.min_lines) +
                             found + result.summary(),
                         result);
  if (result.field_share < params.min_field_share)
    throw TargetNotFound(format("the target covers only %.0f %% of the view (at least %.0f %% "
                                "needed, §3.1.1: the "
                                "whole view must show the target): part of a target?",
                                100.0 * result.field_share, 100.0 * params.min_field_share) +
                             found + result.summary(),
                         result);
  return result;
}

// Shifted as unsigned: shifting a negative column as a signed number is undefined behaviour in C++17.
long long lattice_key(cv::Point2i l) {
  return static_cast<long long>((static_cast<unsigned long long>(static_cast<unsigned int>(l.x)) << 32) |
                                static_cast<unsigned int>(l.y));
}

}  // namespace rice
