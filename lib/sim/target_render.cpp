#include "target_render.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include "raster.h"
#include "core/math_constants.h"

namespace rice::sim {

namespace {

constexpr double kDustMinAreaPx = 3.0;   // below the 65 px dust filter of §3.1.1 ...
constexpr double kDustMaxAreaPx = 40.0;  // ... so the detector must drop them

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); }

void require(bool ok, const char* message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

RenderedTarget render_target(const TargetRenderParams& p, uint64_t seed) {
  require(p.width >= 8 && p.width <= 32768, "TargetRenderParams.width must be in [8, 32768]");
  require(p.height >= 8 && p.height <= 32768, "TargetRenderParams.height must be in [8, 32768]");
  require(std::isfinite(p.pitch_mm) && p.pitch_mm > 0, "TargetRenderParams.pitch_mm must be > 0");
  require(std::isfinite(p.dot_diameter_mm) && p.dot_diameter_mm > 0 && p.dot_diameter_mm < p.pitch_mm,
          "TargetRenderParams.dot_diameter_mm must be in (0, pitch_mm)");
  require(std::isfinite(p.rotation_deg), "TargetRenderParams.rotation_deg must be finite");
  require(p.missing_dots >= 0, "TargetRenderParams.missing_dots must be >= 0");
  require(p.supersample >= 1 && p.supersample <= 16, "TargetRenderParams.supersample must be in [1, 16]");
  require(p.bit_depth == 8 || p.bit_depth == 16, "TargetRenderParams.bit_depth must be 8 or 16");
  require(p.dot_vertices >= 8, "TargetRenderParams.dot_vertices must be >= 8");
  require(p.noise >= 0 && p.dust >= 0, "TargetRenderParams.noise and dust must be >= 0");
  require(p.background_level >= 0 && p.background_level <= 255 && p.dot_level >= 0 && p.dot_level <= 255,
          "TargetRenderParams.background_level and dot_level must be in [0, 255]");
  const LensModel lens(p.lens, cv::Size(p.width, p.height));
  std::mt19937_64 rng(seed);

  // The plane region in view: the inverse image of the frame border, with a
  // margin of two pitches.
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  constexpr int kBorderSamples = 64;
  for (int i = 0; i <= kBorderSamples; ++i) {
    const double t = static_cast<double>(i) / kBorderSamples;
    for (const cv::Point2d& b : {cv::Point2d(t * (p.width - 1), 0), cv::Point2d(t * (p.width - 1), p.height - 1),
                                 cv::Point2d(0, t * (p.height - 1)), cv::Point2d(p.width - 1, t * (p.height - 1))}) {
      const cv::Point2d m = lens.to_mm(b);
      x_lo = std::min(x_lo, m.x), x_hi = std::max(x_hi, m.x);
      y_lo = std::min(y_lo, m.y), y_hi = std::max(y_hi, m.y);
    }
  }
  const double margin = 2 * p.pitch_mm;
  x_lo -= margin, x_hi += margin, y_lo -= margin, y_hi += margin;

  const double rot = p.rotation_deg * kPi / 180.0;
  const double ca = std::cos(rot), sa = std::sin(rot);
  // Lattice nodes whose centre may fall in that region.
  double i_lo = 1e300, i_hi = -1e300, j_lo = 1e300, j_hi = -1e300;
  for (const cv::Point2d& c :
       {cv::Point2d(x_lo, y_lo), cv::Point2d(x_hi, y_lo), cv::Point2d(x_lo, y_hi), cv::Point2d(x_hi, y_hi)}) {
    const cv::Point2d d = c - p.offset_mm;
    const double i = (ca * d.x + sa * d.y) / p.pitch_mm, j = (-sa * d.x + ca * d.y) / p.pitch_mm;
    i_lo = std::min(i_lo, i), i_hi = std::max(i_hi, i), j_lo = std::min(j_lo, j), j_hi = std::max(j_hi, j);
  }
  std::vector<cv::Point2i> nodes;
  for (int j = static_cast<int>(std::floor(j_lo)); j <= static_cast<int>(std::ceil(j_hi)); ++j) {
    for (int i = static_cast<int>(std::floor(i_lo)); i <= static_cast<int>(std::ceil(i_hi)); ++i) {
      if (p.target_size_mm.width > 0 && std::abs(i * p.pitch_mm) > 0.5 * p.target_size_mm.width + 1e-9) continue;
      if (p.target_size_mm.height > 0 && std::abs(j * p.pitch_mm) > 0.5 * p.target_size_mm.height + 1e-9) continue;
      nodes.emplace_back(i, j);
    }
  }

  const cv::Rect frame(0, 0, p.width, p.height);
  struct Placed {
    cv::Point2i node;
    cv::Point2d plane;
    std::vector<cv::Point2d> polygon;  // rasteriser coordinates (pixel centres at +0.5)
    cv::Rect roi;
  };
  std::vector<Placed> in_view;
  for (const auto& n : nodes) {
    const cv::Point2d centre = p.offset_mm + cv::Point2d(ca * n.x - sa * n.y, sa * n.x + ca * n.y) * p.pitch_mm;
    if (centre.x < x_lo || centre.x > x_hi || centre.y < y_lo || centre.y > y_hi) continue;
    Placed d{n, centre, {}, {}};
    const double r = 0.5 * p.dot_diameter_mm;
    for (int k = 0; k < p.dot_vertices; ++k) {
      const double t = 2 * kPi * k / p.dot_vertices;
      d.polygon.push_back(lens.to_px(centre + cv::Point2d(r * std::cos(t), r * std::sin(t))) + cv::Point2d(0.5, 0.5));
    }
    d.roi = pixel_bounds(d.polygon, 1);
    if ((d.roi & frame).empty()) continue;
    in_view.push_back(std::move(d));
  }

  // Missing dots: the listed ones, then missing_dots drawn at random among
  // those in view.
  std::set<std::pair<int, int>> missing;
  for (const auto& m : p.missing) missing.insert({m.x, m.y});
  const int random_missing = std::min<int>(p.missing_dots, static_cast<int>(in_view.size()));
  for (int k = 0, guard = 0; k < random_missing && guard < 100000; ++guard) {
    const size_t pick = std::min(in_view.size() - 1, static_cast<size_t>(uniform01(rng) * in_view.size()));
    if (missing.insert({in_view[pick].node.x, in_view[pick].node.y}).second) ++k;
  }

  RenderedTarget result;
  cv::Mat coverage = cv::Mat::zeros(p.height, p.width, CV_32F);
  cv::Mat scratch;
  for (const auto& d : in_view) {
    if (missing.count({d.node.x, d.node.y})) continue;
    const cv::Mat c = coverage_map(d.polygon, d.roi, p.supersample, scratch);
    const cv::Rect visible = d.roi & frame;
    cv::Mat dst = coverage(visible);
    cv::max(dst, c(visible - d.roi.tl()), dst);
    TargetDotTruth t;
    t.lattice = d.node;
    t.plane_mm = d.plane;
    t.image_px = lens.to_px(d.plane);
    t.complete = visible == d.roi;
    result.dots.push_back(t);
  }

  // Dust: dark irregular specks smaller than the dust filter.
  const int specks = static_cast<int>(std::round(p.dust * p.width * p.height / 10000.0));
  for (int s = 0; s < specks; ++s) {
    // One draw per statement: the order of a call's arguments is unspecified
    // (GCC draws the second first, clang the first), and the image must not
    // depend on the compiler. y first keeps GCC's images.
    const double y = uniform01(rng) * p.height;
    const cv::Point2d centre(uniform01(rng) * p.width, y);
    const double area = kDustMinAreaPx * std::exp(uniform01(rng) * std::log(kDustMaxAreaPx / kDustMinAreaPx));
    const double radius = std::sqrt(area / kPi);
    std::vector<cv::Point2d> polygon;
    for (int k = 0; k < 7; ++k) {
      const double t = 2 * kPi * (k + 0.6 * uniform01(rng) - 0.3) / 7;
      const double rho = radius * (0.75 + 0.5 * uniform01(rng));
      polygon.push_back(centre + cv::Point2d(rho * std::cos(t), rho * std::sin(t)));
    }
    const cv::Rect roi = pixel_bounds(polygon, 1);
    const cv::Rect visible = roi & frame;
    if (visible.empty()) continue;
    const cv::Mat c = coverage_map(polygon, roi, p.supersample, scratch);
    cv::Mat dst = coverage(visible);
    cv::max(dst, c(visible - roi.tl()), dst);
  }

  // Backlit Mylar: the light falls off towards the corners; dots and dust
  // absorb it.
  cv::Mat value(p.height, p.width, CV_32F);
  const double cx = 0.5 * p.width, cy = 0.5 * p.height, corner_sq = cx * cx + cy * cy;
  for (int y = 0; y < p.height; ++y) {
    const float* c = coverage.ptr<float>(y);
    float* v = value.ptr<float>(y);
    for (int x = 0; x < p.width; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double light = 1.0 - p.illumination_gradient * (dx * dx + dy * dy) / corner_sq;
      v[x] = static_cast<float>(light * (p.background_level * (1.0 - c[x]) + p.dot_level * c[x]));
    }
  }
  if (p.noise > 0) {
    cv::Mat noise(p.height, p.width, CV_32F);
    cv::RNG noise_rng(rng());
    noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, p.noise);
    value += noise;
  }
  if (p.bit_depth == 8) {
    value.convertTo(result.image, CV_8UC1);
  } else {
    value.convertTo(result.image, CV_16UC1, 65535.0 / 255.0);
  }
  return result;
}

}  // namespace rice::sim
