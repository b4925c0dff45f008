#include "kernel_outline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <opencv2/imgproc.hpp>
#include "core/math_constants.h"

namespace rice::sim {

namespace {


// Dense samples of the analytic outline before it is resampled evenly by arc
// length: enough that the chords deviate from the curve by far less than a
// supersampled pixel.
constexpr int kDenseSamples = 1024;

// Vertices added along each cut to make it jagged; their offsets taper to 0
// over this share of the cut at both ends, so the broken corners stay sharp.
constexpr int kRoughVertices = 15;
constexpr double kRoughTaper = 0.15;

double cross(const cv::Point2d& o, const cv::Point2d& a, const cv::Point2d& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate_head(double length_mm, double width_mm, const HeadShape& shape) {
  require(std::isfinite(length_mm) && length_mm > 0.0, "head_outline: length_mm must be > 0");
  require(std::isfinite(width_mm) && width_mm > 0.0 && width_mm < length_mm,
          "head_outline: width_mm must be > 0 and < length_mm");
  // p < 2 would give the ends a point (a corner at the tip); p > 8 a rectangle.
  require(shape.blunt_end_exponent >= 2.0 && shape.blunt_end_exponent <= 8.0,
          "head_outline: blunt_end_exponent must be in [2, 8]");
  require(shape.germ_end_exponent >= 2.0 && shape.germ_end_exponent <= 8.0,
          "head_outline: germ_end_exponent must be in [2, 8]");
  require(shape.dorsal_bulge >= 0.0 && shape.dorsal_bulge <= 0.3,
          "head_outline: dorsal_bulge must be in [0, 0.3]");
  // A larger bevel makes the dorsal side concave near the germ end.
  require(shape.germ_bevel >= 0.0 && shape.germ_bevel <= 0.4,
          "head_outline: germ_bevel must be in [0, 0.4]");
  require(shape.vertex_count >= 16 && shape.vertex_count <= 100000,
          "head_outline: vertex_count must be in [16, 100000]");
}

// cos, sin and log|cos| of the dense samples' parameter, shared by all outlines.
struct DenseAngles {
  std::vector<double> cos_phi, sin_phi, log_abs_cos_phi;
};

const DenseAngles& dense_angles() {
  static const DenseAngles angles = [] {
    DenseAngles a;
    for (int i = 0; i < kDenseSamples; ++i) {
      const double phi = 2.0 * kPi * i / kDenseSamples;
      a.cos_phi.push_back(std::cos(phi));
      a.sin_phi.push_back(std::sin(phi));
      a.log_abs_cos_phi.push_back(std::log(std::abs(std::cos(phi))));
    }
    return a;
  }();
  return angles;
}

// The analytic outline at unit half length, counter-clockwise from the blunt tip.
Outline dense_head_curve(const HeadShape& shape) {
  const DenseAngles& angles = dense_angles();
  Outline curve;
  curve.reserve(kDenseSamples);
  const double dorsal_half_width = 1.0 + shape.dorsal_bulge;
  const double ventral_half_width = 1.0;
  const double mean_half_width = 0.5 * (dorsal_half_width + ventral_half_width);
  for (size_t i = 0; i < static_cast<size_t>(kDenseSamples); ++i) {
    const double c = angles.cos_phi[i];
    const double s = angles.sin_phi[i];
    const double p = c >= 0.0 ? shape.blunt_end_exponent : shape.germ_end_exponent;
    // x = sgn(c)|c|^(2/p), y = s satisfies |x|^p + y^2 = 1: the half width
    // sqrt(1 - |x|^p) of the profile, with a round tip for every p.
    const double x = std::copysign(std::exp(angles.log_abs_cos_phi[i] * 2.0 / p), c);
    double y = s * (s >= 0.0 ? dorsal_half_width : ventral_half_width);
    // Shearing the germ end by a convex x^4 lifts its tip towards the dorsal
    // side while keeping both sides convex (the ventral side gains curvature,
    // the dorsal side's own curvature dominates the loss).
    if (x < 0.0) y += shape.germ_bevel * mean_half_width * (x * x) * (x * x);
    curve.emplace_back(x, y);
  }
  return curve;
}

// Resamples a closed polygon to n vertices evenly spaced along its perimeter,
// starting at its first vertex. The new vertices lie on the old edges, so a
// convex polygon stays convex.
Outline resample_closed(const Outline& polygon, int n) {
  const size_t m = polygon.size();
  std::vector<double> cumulative(m + 1, 0.0);
  for (size_t i = 0; i < m; ++i) {
    cumulative[i + 1] = cumulative[i] + cv::norm(polygon[(i + 1) % m] - polygon[i]);
  }
  const double perimeter = cumulative[m];
  Outline out;
  out.reserve(static_cast<size_t>(n));
  size_t edge = 0;
  for (int k = 0; k < n; ++k) {
    const double target = perimeter * k / n;
    while (edge + 1 < m && cumulative[edge + 1] <= target) ++edge;
    const double edge_length = cumulative[edge + 1] - cumulative[edge];
    const double t = edge_length > 0.0 ? (target - cumulative[edge]) / edge_length : 0.0;
    const cv::Point2d& a = polygon[edge];
    const cv::Point2d& b = polygon[(edge + 1) % m];
    out.push_back(a + t * (b - a));
  }
  return out;
}

void rotate(Outline& polygon, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  for (auto& p : polygon) p = cv::Point2d(c * p.x - s * p.y, s * p.x + c * p.y);
}

void translate(Outline& polygon, const cv::Point2d& offset) {
  for (auto& p : polygon) p += offset;
}

// Feret direction folded into (-pi/2, pi/2], so that aligning it with +x
// keeps the blunt end at +x.
double axis_angle(double angle_rad) {
  while (angle_rad > kPi / 2) angle_rad -= kPi;
  while (angle_rad <= -kPi / 2) angle_rad += kPi;
  return angle_rad;
}

// Vertex of a clipped polygon: which cut made it (0: none).
struct TaggedVertex {
  cv::Point2d p;
  int cut = 0;
};

// Sutherland-Hodgman clip to the half plane normal . p >= offset.
std::vector<TaggedVertex> clip(const std::vector<TaggedVertex>& polygon, const cv::Point2d& normal,
                               double offset, int cut) {
  std::vector<TaggedVertex> out;
  const size_t n = polygon.size();
  if (n == 0) return out;
  out.reserve(n + 2);
  for (size_t i = 0; i < n; ++i) {
    const TaggedVertex& a = polygon[i];
    const TaggedVertex& b = polygon[(i + 1) % n];
    const double da = normal.dot(a.p) - offset;
    const double db = normal.dot(b.p) - offset;
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out.push_back({a.p + t * (b.p - a.p), cut});
    }
  }
  return out;
}

// One cut of a fragment: the kept side is normal . p >= offset.
struct Cut {
  cv::Point2d normal;
  double support = 0.0;           // min of normal . p over the head outline
  double depth_share = 0.0;       // share of the missing length this cut takes
  std::vector<double> roughness;  // offsets along normal of the vertices added to the cut
};

// The fragment left when each cut removes depth_share * depth of the kernel,
// measured along its normal; roughness vertices inserted along each cut edge.
std::vector<TaggedVertex> cut_head(const std::vector<TaggedVertex>& head,
                                   const std::array<Cut, 2>& cuts, double depth) {
  std::vector<TaggedVertex> piece = head;
  for (int k = 0; k < 2; ++k) {
    const Cut& cut = cuts[static_cast<size_t>(k)];
    if (cut.depth_share <= 0.0) continue;
    piece = clip(piece, cut.normal, cut.support + cut.depth_share * depth, k + 1);
  }
  if (piece.size() < 3) return {};
  std::vector<TaggedVertex> out;
  out.reserve(piece.size() + 2 * kRoughVertices);
  const size_t n = piece.size();
  for (size_t i = 0; i < n; ++i) {
    const TaggedVertex& a = piece[i];
    const TaggedVertex& b = piece[(i + 1) % n];
    out.push_back(a);
    // Clipping a convex outline leaves the cut as the one edge between two
    // vertices of that cut.
    if (a.cut == 0 || a.cut != b.cut) continue;
    const Cut& cut = cuts[static_cast<size_t>(a.cut - 1)];
    if (cut.roughness.empty()) continue;
    for (int r = 0; r < kRoughVertices; ++r) {
      const double t = (r + 1.0) / (kRoughVertices + 1.0);
      const double taper = std::min(1.0, std::min(t, 1.0 - t) / kRoughTaper);
      const cv::Point2d on_cut = a.p + t * (b.p - a.p);
      out.push_back({on_cut + cut.roughness[static_cast<size_t>(r)] * taper * cut.normal, 0});
    }
  }
  return out;
}

std::vector<cv::Point2d> points_of(const std::vector<TaggedVertex>& polygon) {
  std::vector<cv::Point2d> points;
  points.reserve(polygon.size());
  for (const auto& v : polygon) points.push_back(v.p);
  return points;
}

}  // namespace

std::vector<cv::Point2d> convex_hull(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2d> distinct = points;
  std::sort(distinct.begin(), distinct.end(), [](const cv::Point2d& a, const cv::Point2d& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 3) return distinct;
  // cv::convexHull takes 32-bit points: it chooses the vertices on a float
  // copy, and the hull returned is made of the exact double points.
  const std::vector<cv::Point2f> as_float(distinct.begin(), distinct.end());
  std::vector<int> indices;
  cv::convexHull(as_float, indices, /*clockwise=*/false, /*returnPoints=*/false);
  std::vector<cv::Point2d> hull;
  hull.reserve(indices.size());
  for (const int i : indices) hull.push_back(distinct[static_cast<size_t>(i)]);
  return hull;
}

FeretMeasure feret_measure(const std::vector<cv::Point2d>& points) {
  FeretMeasure result;
  const std::vector<cv::Point2d> hull = convex_hull(points);
  const size_t m = hull.size();
  if (m < 2) {
    if (m == 1) result.end0 = result.end1 = hull[0];
    return result;
  }
  double best_sq = -1.0;
  auto consider = [&](const cv::Point2d& a, const cv::Point2d& b) {
    const cv::Point2d d = b - a;
    const double sq = d.dot(d);
    if (sq > best_sq) {
      best_sq = sq;
      result.end0 = a;
      result.end1 = b;
    }
  };
  if (m == 2) {
    consider(hull[0], hull[1]);
  } else {
    // Rotating calipers: for each hull edge, the vertex farthest from its
    // line is antipodal to both edge ends; the farthest pair is antipodal.
    size_t j = 1;
    for (size_t i = 0; i < m; ++i) {
      const cv::Point2d& a = hull[i];
      const cv::Point2d& b = hull[(i + 1) % m];
      while (cross(a, b, hull[(j + 1) % m]) > cross(a, b, hull[j])) j = (j + 1) % m;
      consider(a, hull[j]);
      consider(b, hull[j]);
    }
  }
  result.length = std::sqrt(best_sq);
  const cv::Point2d direction = (result.end1 - result.end0) / result.length;
  result.angle_rad = std::atan2(direction.y, direction.x);
  const cv::Point2d normal(-direction.y, direction.x);
  double lo = normal.dot(hull[0]);
  double hi = lo;
  for (const auto& p : hull) {
    lo = std::min(lo, normal.dot(p));
    hi = std::max(hi, normal.dot(p));
  }
  result.width = hi - lo;
  return result;
}

double polygon_area(const Outline& polygon) {
  double twice_area = 0.0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d& a = polygon[i];
    const cv::Point2d& b = polygon[(i + 1) % n];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::abs(twice_area);
}

cv::Point2d polygon_centroid(const Outline& polygon) {
  const size_t n = polygon.size();
  if (n == 0) return {};
  // Relative to the first vertex, so that far-off polygons keep their precision.
  const cv::Point2d origin = polygon[0];
  double twice_area = 0.0;
  cv::Point2d moment(0.0, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d a = polygon[i] - origin;
    const cv::Point2d b = polygon[(i + 1) % n] - origin;
    const double w = a.x * b.y - b.x * a.y;
    twice_area += w;
    moment += w * (a + b);
  }
  double extent = 0.0;
  for (const auto& p : polygon) extent = std::max(extent, cv::norm(p - origin));
  if (std::abs(twice_area) <= 1e-12 * extent * extent) {
    cv::Point2d mean(0.0, 0.0);
    for (const auto& p : polygon) mean += p;
    return mean / static_cast<double>(n);
  }
  return origin + moment / (3.0 * twice_area);
}

Outline head_outline(double length_mm, double width_mm, const HeadShape& shape) {
  validate_head(length_mm, width_mm, shape);
  Outline outline = resample_closed(dense_head_curve(shape), shape.vertex_count);
  for (auto& p : outline) p = cv::Point2d(p.x * 0.5 * length_mm, p.y * 0.5 * width_mm);
  // The bevel tilts the longest caliper slightly off the x axis: align it and
  // rescale until the Feret length and width are the requested ones. Each
  // step changes the shape by a tiny affine map, so this converges in a few.
  for (int iteration = 0; iteration < 50; ++iteration) {
    const FeretMeasure feret = feret_measure(outline);
    const double tilt = axis_angle(feret.angle_rad);
    rotate(outline, -tilt);
    double y_min = outline[0].y;
    double y_max = y_min;
    for (const auto& p : outline) {
      y_min = std::min(y_min, p.y);
      y_max = std::max(y_max, p.y);
    }
    const double x_scale = length_mm / feret.length;
    const double y_scale = width_mm / (y_max - y_min);
    for (auto& p : outline) p = cv::Point2d(p.x * x_scale, p.y * y_scale);
    if (std::abs(tilt) < 1e-14 && std::abs(x_scale - 1.0) < 1e-14 &&
        std::abs(y_scale - 1.0) < 1e-14) {
      break;
    }
  }
  translate(outline, -polygon_centroid(outline));
  return outline;
}

Fragment broken_outline(double head_length_mm, double head_width_mm, const FragmentSpec& spec,
                        std::mt19937_64& rng, const HeadShape& shape) {
  require(std::isfinite(spec.length_fraction) && spec.length_fraction > 0.0 &&
              spec.length_fraction < 1.0,
          "broken_outline: length_fraction must be in (0, 1)");
  require(spec.germ_side_share >= 0.0 && spec.germ_side_share <= 1.0,
          "broken_outline: germ_side_share must be in [0, 1]");
  // Beyond 45 degrees a cut runs along the kernel rather than across it.
  require(std::abs(spec.germ_cut_tilt_rad) <= kPi / 4,
          "broken_outline: germ_cut_tilt_rad must be in [-pi/4, pi/4]");
  require(std::abs(spec.blunt_cut_tilt_rad) <= kPi / 4,
          "broken_outline: blunt_cut_tilt_rad must be in [-pi/4, pi/4]");
  require(spec.cut_roughness_mm >= 0.0 && spec.cut_roughness_mm <= 0.1 * head_width_mm,
          "broken_outline: cut_roughness_mm must be in [0, head_width_mm / 10]");
  const Outline head = head_outline(head_length_mm, head_width_mm, shape);

  std::vector<TaggedVertex> tagged;
  tagged.reserve(head.size());
  for (const auto& p : head) tagged.push_back({p, 0});

  // Cut 1 breaks off the germ end (-x), cut 2 the blunt end (+x); each
  // normal points into the fragment.
  std::array<Cut, 2> cuts;
  cuts[0].normal = cv::Point2d(std::cos(spec.germ_cut_tilt_rad), std::sin(spec.germ_cut_tilt_rad));
  cuts[0].depth_share = spec.germ_side_share;
  cuts[1].normal =
      -cv::Point2d(std::cos(spec.blunt_cut_tilt_rad), std::sin(spec.blunt_cut_tilt_rad));
  cuts[1].depth_share = 1.0 - spec.germ_side_share;
  double max_depth = 0.0;
  for (auto& cut : cuts) {
    double lo = cut.normal.dot(head[0]);
    double hi = lo;
    for (const auto& p : head) {
      lo = std::min(lo, cut.normal.dot(p));
      hi = std::max(hi, cut.normal.dot(p));
    }
    cut.support = lo;
    max_depth = std::max(max_depth, hi - lo);
    if (cut.depth_share > 0.0 && spec.cut_roughness_mm > 0.0) {
      for (int r = 0; r < kRoughVertices; ++r) {
        // Drawn as raw bits, not via uniform_real_distribution, whose
        // algorithm the standard leaves to the library.
        const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
        cut.roughness.push_back((2.0 * u - 1.0) * spec.cut_roughness_mm);
      }
    }
  }

  // Removing more never lengthens the piece (the pieces are nested), so the
  // depth that gives the requested Feret length is found by bisection: at
  // depth 0 the piece is the whole kernel, at max_depth it is empty.
  const double target_length = spec.length_fraction * head_length_mm;
  double lo = 0.0;
  double hi = max_depth;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-14 * max_depth; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    const std::vector<TaggedVertex> piece = cut_head(tagged, cuts, mid);
    const double length = piece.empty() ? 0.0 : feret_measure(points_of(piece)).length;
    if (length > target_length) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  std::vector<TaggedVertex> piece = cut_head(tagged, cuts, lo);

  Fragment fragment;
  fragment.outline = points_of(piece);
  for (size_t i = 0; i < piece.size(); ++i) {
    if (piece[i].cut != 0) fragment.cut_corners.push_back(static_cast<int>(i));
  }
  translate(fragment.outline, -polygon_centroid(fragment.outline));
  return fragment;
}

}  // namespace rice::sim
