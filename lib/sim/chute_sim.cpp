#include "chute_sim.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "kernel_outline.h"
#include "raster.h"

namespace rice::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Every head kernel is at least this share of the nominal head length, and
// every fragment shorter than broken_max_fraction <= this share, so the truth
// "broken" is the length rule of §4.1 with tau = 3/4 of the head length.
constexpr double kMinHeadFraction = 0.8;

// Rim: the outline scatters more of the dark-field light than the body, over
// about this depth.
constexpr double kRimDepthMm = 0.15;

// Per-kernel brightness spread: small, so that a tile histogram keeps one
// narrow foreground peak (§3.3.1 peak detector).
constexpr double kKernelGainSd = 0.02;

// Cut tilt of broken ends from perpendicular to the axis, and roughness of the
// broken surface (below half a pixel at 12 px/mm: no notches).
constexpr double kMaxCutTiltRad = 20.0 * kPi / 180.0;
constexpr double kMinCutRoughnessMm = 0.01;
constexpr double kMaxCutRoughnessMm = 0.04;

// Middle pieces (broken at both ends) need room for two cuts across the width.
constexpr double kMiddlePieceProbability = 0.3;
constexpr double kMiddlePieceMinLengthPerWidth = 1.5;

// The background takes this share of the kernels' illumination fall-off: it
// is stray light, less directional than the strobe on the kernels.
constexpr double kBackgroundFalloffShare = 0.5;

// Dust (§3.3.2): specks well below the 100 px dust area, dimmer than kernels.
constexpr double kDustMinAreaPx = 1.0;
constexpr double kDustMaxAreaPx = 30.0;
constexpr double kDustClusterProbability = 0.15;
constexpr int kDustClusterMinSpecks = 2;
constexpr int kDustClusterMaxSpecks = 5;
constexpr double kDustClusterSpeckMaxAreaPx = 10.0;  // a whole cluster stays under 50 px
constexpr double kDustClusterRadiusPx = 6.0;
constexpr double kDustMinLevel = 30.0;
constexpr double kDustMaxLevel = 90.0;

// Explicit distributions: the standard's distribution algorithms are left to
// the library, the engine's output is not, so frames are the same everywhere.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // 53 bits
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

int uniform_int(std::mt19937_64& rng, int lo, int hi) {  // inclusive
  const double u = uniform01(rng);
  return std::min(hi, lo + static_cast<int>(u * (hi - lo + 1)));
}

double standard_normal(std::mt19937_64& rng) {  // Marsaglia polar method
  for (;;) {
    const double u = 2.0 * uniform01(rng) - 1.0;
    const double v = 2.0 * uniform01(rng) - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

uint64_t poisson(std::mt19937_64& rng, double mean) {
  // Knuth's product of uniforms, in chunks: a sum of independent Poisson
  // variables is Poisson, and exp(-chunk) stays far from underflow.
  constexpr double kChunk = 30.0;
  uint64_t count = 0;
  while (mean > 0.0) {
    const double part = std::min(mean, kChunk);
    mean -= part;
    const double limit = std::exp(-part);
    double product = uniform01(rng);
    while (product > limit) {
      ++count;
      product *= uniform01(rng);
    }
  }
  return count;
}

// Inverse of the standard normal CDF, by bisection (table building only).
double inverse_normal_cdf(double p) {
  double lo = -10.0;
  double hi = 10.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Rim weight (1 at the outline, 0 at kRimDepthMm inside) as a function of the
// coverage blurred by a Gaussian of sigma = depth / 2. Across a straight edge
// the blurred coverage is Phi(d / sigma) at depth d, so d follows from it; and
// a Gaussian blur of a small coverage map costs far less than a distance
// transform of the supersampled mask (0.3 ms per kernel at 4x).
constexpr int kRimTableSize = 1024;
constexpr double kRimSigmaPerDepth = 0.5;

const std::vector<float>& rim_weight_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(kRimTableSize + 1);
    for (int i = 0; i <= kRimTableSize; ++i) {
      const double blurred = static_cast<double>(i) / kRimTableSize;
      const double depth_share = blurred <= 0.5   ? 0.0
                                 : blurred >= 1.0 ? 1.0
                                                  : inverse_normal_cdf(blurred) * kRimSigmaPerDepth;
      t[static_cast<size_t>(i)] =
          static_cast<float>(depth_share < 1.0 ? 1.0 - depth_share * depth_share : 0.0);
    }
    return t;
  }();
  return table;
}

// One kernel drawn on its own region of interest (which may extend beyond the
// frame): the share of each pixel it covers, and its light premultiplied by
// that share, before the illumination fall-off.
struct RenderedKernel {
  std::vector<cv::Point2d> polygon_px;
  cv::Rect roi;       // in image pixels
  cv::Mat coverage;   // CV_32F, roi size
  cv::Mat light;      // CV_32F, roi size
  cv::Mat footprint;  // CV_8U, roi size: 255 where coverage >= 0.5 inside the frame
  cv::Rect in_frame;  // roi clipped to the frame, in image pixels
};

void render_kernel(RenderedKernel& kernel, const SimParams& params, double gain, cv::Mat& scratch) {
  kernel.coverage = coverage_map(kernel.polygon_px, kernel.roi, params.supersample, scratch);
  const double rim_sigma_px = kRimSigmaPerDepth * kRimDepthMm * params.pixels_per_mm;
  cv::Mat blurred;
  cv::GaussianBlur(kernel.coverage, blurred, cv::Size(0, 0), rim_sigma_px, rim_sigma_px,
                   cv::BORDER_CONSTANT);
  const std::vector<float>& rim_weight = rim_weight_table();
  const float body = static_cast<float>(gain * params.kernel_level);
  const float rim_gain = static_cast<float>(gain * (params.rim_level - params.kernel_level));
  kernel.light.create(kernel.roi.size(), CV_32F);
  for (int r = 0; r < kernel.roi.height; ++r) {
    const float* c = kernel.coverage.ptr<float>(r);
    const float* b = blurred.ptr<float>(r);
    float* l = kernel.light.ptr<float>(r);
    for (int col = 0; col < kernel.roi.width; ++col) {
      const int bin = std::clamp(static_cast<int>(b[col] * kRimTableSize + 0.5f), 0, kRimTableSize);
      l[col] = c[col] * (body + rim_gain * rim_weight[static_cast<size_t>(bin)]);
    }
  }
}

// An irregular speck of dust of about area_px pixels around centre.
std::vector<cv::Point2d> dust_polygon(std::mt19937_64& rng, const cv::Point2d& centre,
                                      double area_px) {
  constexpr int kVertices = 7;
  const double elongation = uniform(rng, 1.0, 2.0);
  const double angle = uniform(rng, 0.0, kPi);
  const double radius = std::sqrt(area_px / kPi);
  const double ca = std::cos(angle);
  const double sa = std::sin(angle);
  std::vector<cv::Point2d> polygon;
  for (int i = 0; i < kVertices; ++i) {
    const double t = 2.0 * kPi * (i + uniform(rng, -0.3, 0.3)) / kVertices;
    const double rho = radius * uniform(rng, 0.75, 1.25);
    const double x = rho * std::cos(t) * std::sqrt(elongation);
    const double y = rho * std::sin(t) / std::sqrt(elongation);
    polygon.emplace_back(centre.x + ca * x - sa * y, centre.y + sa * x + ca * y);
  }
  return polygon;
}

void draw_dust(cv::Mat& background, const cv::Mat& illumination, const SimParams& params,
               std::mt19937_64& rng, const std::vector<cv::Point2d>& polygon, cv::Mat& scratch) {
  const cv::Rect frame(0, 0, params.width, params.height);
  const cv::Rect roi = pixel_bounds(polygon, 1);
  const cv::Rect visible = roi & frame;
  const double level = uniform(rng, kDustMinLevel, kDustMaxLevel);
  if (visible.empty()) return;
  const cv::Mat coverage = coverage_map(polygon, roi, params.supersample, scratch);
  for (int y = visible.y; y < visible.y + visible.height; ++y) {
    float* b = background.ptr<float>(y);
    const float* f = illumination.ptr<float>(y);
    const float* c = coverage.ptr<float>(y - roi.y);
    for (int x = visible.x; x < visible.x + visible.width; ++x) {
      const float coverage_share = c[x - roi.x];
      if (coverage_share <= 0.0f) continue;
      const float speck = static_cast<float>(level) * f[x];
      const float blended = b[x] + coverage_share * (speck - b[x]);
      b[x] = std::max(b[x], blended);
    }
  }
}

void require(bool ok, const char* message) {
  if (!ok) throw std::invalid_argument(message);
}

bool finite_in(double value, double lo, double hi) {
  return std::isfinite(value) && value >= lo && value <= hi;
}

}  // namespace

const char* to_string(TruthStatus status) {
  switch (status) {
    case TruthStatus::single: return "single";
    case TruthStatus::touching: return "touching";
    case TruthStatus::edge: return "edge";
  }
  return "unknown";
}

void validate(const SimParams& p) {
  require(p.width >= 1 && p.width <= 32768, "SimParams.width must be in [1, 32768]");
  require(p.height >= 1 && p.height <= 32768, "SimParams.height must be in [1, 32768]");
  require(finite_in(p.pixels_per_mm, 1e-3, 1000.0) && p.pixels_per_mm > 0.0,
          "SimParams.pixels_per_mm must be > 0 (and at most 1000)");
  require(finite_in(p.broken_fraction, 0.0, 1.0), "SimParams.broken_fraction must be in [0, 1]");
  // The union of the kernels covers this share; 1 would need infinitely many.
  require(finite_in(p.coverage, 0.0, 0.9), "SimParams.coverage must be in [0, 0.9]");
  require(finite_in(p.head_length_mm, 1e-3, 1000.0), "SimParams.head_length_mm must be > 0");
  require(finite_in(p.head_length_sd_mm, 0.0, 0.25 * p.head_length_mm),
          "SimParams.head_length_sd_mm must be in [0, head_length_mm / 4]");
  require(finite_in(p.head_width_mm, 1e-3, 0.7 * p.head_length_mm),
          "SimParams.head_width_mm must be > 0 and at most 0.7 * head_length_mm");
  require(finite_in(p.head_width_sd_mm, 0.0, 0.25 * p.head_width_mm),
          "SimParams.head_width_sd_mm must be in [0, head_width_mm / 4]");
  require(finite_in(p.broken_min_fraction, 0.05, kMinHeadFraction),
          "SimParams.broken_min_fraction must be in [0.05, 0.8]");
  require(finite_in(p.broken_max_fraction, 0.05, kMinHeadFraction) &&
              p.broken_max_fraction > p.broken_min_fraction,
          "SimParams.broken_max_fraction must be > broken_min_fraction and at most 0.8 "
          "(head kernels are at least 0.8 * head_length_mm)");
  require(finite_in(p.illumination_gradient, 0.0, 1.0),
          "SimParams.illumination_gradient must be in [0, 1]");
  require(finite_in(p.dust, 0.0, 1000.0), "SimParams.dust must be in [0, 1000] per 10,000 pixels");
  require(finite_in(p.noise, 0.0, 255.0), "SimParams.noise must be in [0, 255]");
  require(p.background_level >= 0 && p.background_level <= 255,
          "SimParams.background_level must be in [0, 255]");
  require(p.kernel_level > p.background_level && p.kernel_level <= 255,
          "SimParams.kernel_level must be > background_level and <= 255");
  require(p.rim_level >= 0 && p.rim_level <= 255, "SimParams.rim_level must be in [0, 255]");
  require(p.supersample >= 1 && p.supersample <= 16, "SimParams.supersample must be in [1, 16]");
  try {
    LensParams lens = p.lens;
    lens.pixels_per_mm = p.pixels_per_mm;
    LensModel(lens, cv::Size(std::max(1, p.width), std::max(1, p.height)));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("SimParams.lens: ") + e.what());
  }
  require(finite_in(p.tumbling_fraction, 0.0, 1.0), "SimParams.tumbling_fraction must be in [0, 1]");
  require(finite_in(p.max_tilt_deg, 0.0, 90.0), "SimParams.max_tilt_deg must be in [0, 90] degrees");
}

ChuteSimulator::ChuteSimulator(const SimParams& params, uint64_t seed)
    : params_(params), rng_(seed) {
  validate(params_);
  const int w = params_.width;
  const int h = params_.height;
  kernel_illumination_.create(h, w, CV_32F);
  background_.create(h, w, CV_32F);
  const double cx = 0.5 * w;
  const double cy = 0.5 * h;
  const double corner_sq = cx * cx + cy * cy;
  for (int y = 0; y < h; ++y) {
    float* k = kernel_illumination_.ptr<float>(y);
    float* b = background_.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - cx;
      const double dy = y + 0.5 - cy;
      const double r_sq = (dx * dx + dy * dy) / corner_sq;  // r = 1 at the corners
      k[x] = static_cast<float>(1.0 - params_.illumination_gradient * r_sq);
      b[x] = static_cast<float>(
          params_.background_level *
          (1.0 - kBackgroundFalloffShare * params_.illumination_gradient * r_sq));
    }
  }

  if (params_.lens.focal_px > 0.0) {
    LensParams lens = params_.lens;
    lens.pixels_per_mm = params_.pixels_per_mm;
    lens_ = std::make_shared<LensModel>(lens, cv::Size(w, h));
    // The plane seen by the frame (its border mapped back), grown by the longest kernel's half length.
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (int i = 0; i <= 64; ++i) {
      const double t = i / 64.0;
      for (const cv::Point2d& b : {cv::Point2d(t * (w - 1), 0), cv::Point2d(t * (w - 1), h - 1),
                                   cv::Point2d(0, t * (h - 1)), cv::Point2d(w - 1, t * (h - 1))}) {
        const cv::Point2d m = lens_->to_mm(b);
        x_lo = std::min(x_lo, m.x), x_hi = std::max(x_hi, m.x), y_lo = std::min(y_lo, m.y), y_hi = std::max(y_hi, m.y);
      }
    }
    const double margin_mm =
        0.5 * (params_.head_length_mm + 6.0 * params_.head_length_sd_mm) + 2.0 / params_.pixels_per_mm;
    placement_mm_ = cv::Rect2d(x_lo - margin_mm, y_lo - margin_mm, x_hi - x_lo + 2 * margin_mm,
                               y_hi - y_lo + 2 * margin_mm);
  }

  // Allocated now, so that the first frame is not the slow one.
  rim_weight_table();
  coverage_frame_ = cv::Mat::zeros(h, w, CV_32F);
  light_frame_ = cv::Mat::zeros(h, w, CV_32F);
  background_frame_ = background_.clone();
  if (params_.noise > 0.0) noise_frame_ = cv::Mat::zeros(h, w, CV_32F);

  // Mean kernel area, from nominal outlines: a head kernel, and fragments
  // over the range of broken lengths in the proportions next_frame() makes.
  const double length = params_.head_length_mm;
  const double width = params_.head_width_mm;
  const double head_area = polygon_area(head_outline(length, width));
  double fragment_area = 0.0;
  constexpr int kFractionSteps = 8;
  std::mt19937_64 unused_rng(0);  // no roughness: broken_outline draws nothing
  for (int i = 0; i < kFractionSteps; ++i) {
    const double fraction =
        params_.broken_min_fraction +
        (i + 0.5) / kFractionSteps * (params_.broken_max_fraction - params_.broken_min_fraction);
    FragmentSpec spec;
    spec.length_fraction = fraction;
    spec.germ_side_share = 1.0;
    const double blunt_piece =
        polygon_area(broken_outline(length, width, spec, unused_rng).outline);
    spec.germ_side_share = 0.0;
    const double germ_piece = polygon_area(broken_outline(length, width, spec, unused_rng).outline);
    double area = 0.5 * (blunt_piece + germ_piece);
    if (fraction * length >= kMiddlePieceMinLengthPerWidth * width) {
      spec.germ_side_share = 0.5;
      const double middle_piece =
          polygon_area(broken_outline(length, width, spec, unused_rng).outline);
      area = (1.0 - kMiddlePieceProbability) * area + kMiddlePieceProbability * middle_piece;
    }
    fragment_area += area / kFractionSteps;
  }
  const double mean_area_mm2 =
      (1.0 - params_.broken_fraction) * head_area + params_.broken_fraction * fragment_area;
  const double mean_area_px = mean_area_mm2 * params_.pixels_per_mm * params_.pixels_per_mm;
  // Boolean model: with centres a Poisson process of density lambda, a point
  // is uncovered with probability exp(-lambda * mean area), so this density
  // makes the union of the kernels cover `coverage` of the frame on average.
  kernel_density_px_ = -std::log(1.0 - params_.coverage) / mean_area_px;
}

SimFrame ChuteSimulator::next_frame() {
  const SimParams& p = params_;
  const int w = p.width;
  const int h = p.height;
  const double ppm = p.pixels_per_mm;
  const cv::Rect frame(0, 0, w, h);

  SimFrame result;
  result.index = frame_index_++;

  // Centres are placed over the frame grown by the longest kernel's half
  // length, so kernels cut by the frame are as frequent as in a real flow.
  const double margin_px = 0.5 * (p.head_length_mm + 6.0 * p.head_length_sd_mm) * ppm + 2.0;
  const double place_w = w + 2.0 * margin_px;
  const double place_h = h + 2.0 * margin_px;
  const double place_area_px =
      lens_ ? placement_mm_.area() * ppm * ppm : place_w * place_h;
  const uint64_t candidates = poisson(rng_, kernel_density_px_ * place_area_px);

  std::vector<RenderedKernel> rendered;
  std::vector<KernelTruth> truths;
  for (uint64_t k = 0; k < candidates; ++k) {
    // With a lens, (cx, cy) is the centre on the plane in mm (the same draws, other bounds).
    const double cx = lens_ ? uniform(rng_, placement_mm_.x, placement_mm_.x + placement_mm_.width)
                            : uniform(rng_, -margin_px, w + margin_px);
    const double cy = lens_ ? uniform(rng_, placement_mm_.y, placement_mm_.y + placement_mm_.height)
                            : uniform(rng_, -margin_px, h + margin_px);
    const double angle = uniform(rng_, 0.0, kPi);
    // Random mirror images: either end may lead and either side face up,
    // although the angle covers only half a turn.
    const bool mirror_x = uniform01(rng_) < 0.5;
    const bool mirror_y = uniform01(rng_) < 0.5;
    const bool broken = uniform01(rng_) < p.broken_fraction;
    HeadShape shape;
    shape.blunt_end_exponent = uniform(rng_, 2.6, 3.0);
    shape.germ_end_exponent = uniform(rng_, 2.2, 2.4);
    shape.dorsal_bulge = uniform(rng_, 0.03, 0.09);
    shape.germ_bevel = uniform(rng_, 0.14, 0.26);
    double length = p.head_length_mm + p.head_length_sd_mm * standard_normal(rng_);
    length = std::max(length, kMinHeadFraction * p.head_length_mm);
    double width = p.head_width_mm + p.head_width_sd_mm * standard_normal(rng_);
    width = std::clamp(width, 0.5 * p.head_width_mm, 0.8 * length);
    const double gain = 1.0 + kKernelGainSd * std::clamp(standard_normal(rng_), -2.5, 2.5);

    Outline outline;
    if (broken) {
      // Broken lengths are shares of the nominal head length (§4.1 rule).
      const double broken_length =
          p.head_length_mm * uniform(rng_, p.broken_min_fraction, p.broken_max_fraction);
      length = std::max(length, broken_length / 0.97);  // leave something to break off
      FragmentSpec spec;
      spec.length_fraction = broken_length / length;
      const bool middle = broken_length >= kMiddlePieceMinLengthPerWidth * width &&
                          uniform01(rng_) < kMiddlePieceProbability;
      const bool keep_germ_end = uniform01(rng_) < 0.5;
      spec.germ_side_share = middle ? uniform(rng_, 0.2, 0.8) : (keep_germ_end ? 0.0 : 1.0);
      spec.germ_cut_tilt_rad = uniform(rng_, -kMaxCutTiltRad, kMaxCutTiltRad);
      spec.blunt_cut_tilt_rad = uniform(rng_, -kMaxCutTiltRad, kMaxCutTiltRad);
      spec.cut_roughness_mm =
          std::min(uniform(rng_, kMinCutRoughnessMm, kMaxCutRoughnessMm), 0.05 * width);
      outline = broken_outline(length, width, spec, rng_, shape).outline;
    } else {
      outline = head_outline(length, width, shape);
    }

    // §4.3: a tumbling kernel is seen foreshortened along its axis (x of the outline).
    double tilt = 0.0;
    if (p.tumbling_fraction > 0.0 && uniform01(rng_) < p.tumbling_fraction) {
      tilt = uniform(rng_, 0.0, p.max_tilt_deg * kPi / 180.0);
    }
    const double foreshortening = std::cos(tilt);

    RenderedKernel kernel;
    kernel.polygon_px.reserve(outline.size());
    std::vector<cv::Point2d> flat_polygon_px;  // as if lying flat: the truth's measures
    flat_polygon_px.reserve(outline.size());
    const double ca = std::cos(angle);
    const double sa = std::sin(angle);
    std::vector<cv::Point2d> flat_polygon_mm;  // with a lens: the truth's measures on the plane
    if (!lens_) {
      for (const auto& v : outline) {
        const double x = (mirror_x ? -v.x : v.x) * ppm;
        const double y = (mirror_y ? -v.y : v.y) * ppm;
        flat_polygon_px.emplace_back(cx + ca * x - sa * y, cy + sa * x + ca * y);
        const double seen_x = x * foreshortening;
        kernel.polygon_px.emplace_back(cx + ca * seen_x - sa * y, cy + sa * seen_x + ca * y);
      }
    } else {
      // Plane mm through the lens; +0.5: the lens has pixel centres at integers, the rasteriser at +0.5.
      for (const auto& v : outline) {
        const double x = mirror_x ? -v.x : v.x;
        const double y = mirror_y ? -v.y : v.y;
        flat_polygon_mm.emplace_back(cx + ca * x - sa * y, cy + sa * x + ca * y);
        const double seen_x = x * foreshortening;
        kernel.polygon_px.push_back(lens_->to_px({cx + ca * seen_x - sa * y, cy + sa * seen_x + ca * y}) +
                                    cv::Point2d(0.5, 0.5));
      }
    }
    kernel.roi = pixel_bounds(kernel.polygon_px, 1);
    kernel.in_frame = kernel.roi & frame;
    if (kernel.in_frame.empty()) continue;
    render_kernel(kernel, p, gain, fine_scratch_);
    const cv::Rect local(kernel.in_frame.x - kernel.roi.x, kernel.in_frame.y - kernel.roi.y,
                         kernel.in_frame.width, kernel.in_frame.height);
    if (cv::countNonZero(kernel.coverage(local) > 0.0f) == 0) continue;  // not in view
    kernel.footprint = cv::Mat::zeros(kernel.roi.size(), CV_8UC1);
    cv::Mat footprint_in_frame = kernel.footprint(local);
    cv::compare(kernel.coverage(local), 0.5, footprint_in_frame, cv::CMP_GE);

    KernelTruth truth;
    truth.id = next_kernel_id_++;
    // Measured on the placed polygon, so that length and angle come from the
    // same caliper; a rotation and a scale change them by rounding only.
    const FeretMeasure feret_px = lens_ ? feret_measure(flat_polygon_mm) : feret_measure(flat_polygon_px);
    truth.length_mm = lens_ ? feret_px.length : feret_px.length / ppm;
    truth.width_mm = lens_ ? feret_px.width : feret_px.width / ppm;
    truth.area_mm2 = polygon_area(outline);
    truth.broken = broken;
    truth.centroid_px = polygon_centroid(kernel.polygon_px);
    truth.tilt_rad = tilt;
    truth.angle_rad = std::fmod(feret_px.angle_rad + 2.0 * kPi, kPi);
    if (truth.angle_rad >= kPi) truth.angle_rad = 0.0;  // rounding of fmod just below pi

    bool cut_by_frame = false;
    for (const auto& v : kernel.polygon_px) {
      if (v.x < 0.0 || v.y < 0.0 || v.x > w || v.y > h) cut_by_frame = true;
    }
    const cv::Rect& f = kernel.in_frame;
    const cv::Mat& fp = kernel.footprint;
    auto any_on = [&](const cv::Rect& image_rect) {
      return cv::countNonZero(fp(image_rect - kernel.roi.tl())) > 0;
    };
    if (f.x == 0 && any_on(cv::Rect(0, f.y, 1, f.height))) cut_by_frame = true;
    if (f.y == 0 && any_on(cv::Rect(f.x, 0, f.width, 1))) cut_by_frame = true;
    if (f.x + f.width == w && any_on(cv::Rect(w - 1, f.y, 1, f.height))) cut_by_frame = true;
    if (f.y + f.height == h && any_on(cv::Rect(f.x, h - 1, f.width, 1))) cut_by_frame = true;
    truth.status = cut_by_frame ? TruthStatus::edge : TruthStatus::single;

    truths.push_back(truth);
    rendered.push_back(std::move(kernel));
  }

  // Touching: a footprint 8-connected to another, i.e. overlapping it once
  // dilated by 3x3. The ROIs carry a one-pixel empty margin, so the dilation
  // stays inside them.
  const cv::Mat neighbourhood = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  std::vector<bool> touching(rendered.size(), false);
  for (size_t i = 0; i < rendered.size(); ++i) {
    cv::Mat grown;
    bool grown_ready = false;
    for (size_t j = 0; j < rendered.size(); ++j) {
      if (i == j) continue;
      const cv::Rect grown_box(rendered[i].in_frame.x - 1, rendered[i].in_frame.y - 1,
                               rendered[i].in_frame.width + 2, rendered[i].in_frame.height + 2);
      const cv::Rect overlap = grown_box & rendered[j].in_frame & rendered[i].roi;
      if (overlap.empty()) continue;
      if (!grown_ready) {
        cv::dilate(rendered[i].footprint, grown, neighbourhood);
        grown_ready = true;
      }
      cv::Mat both;
      cv::bitwise_and(grown(overlap - rendered[i].roi.tl()),
                      rendered[j].footprint(overlap - rendered[j].roi.tl()), both);
      if (cv::countNonZero(both) > 0) {
        touching[i] = true;
        break;
      }
    }
  }
  for (size_t i = 0; i < truths.size(); ++i) {
    if (touching[i] && truths[i].status == TruthStatus::single) {
      truths[i].status = TruthStatus::touching;
    }
  }

  // Composite: where kernels overlap, the brighter wins. The frame-sized
  // buffers are kept between frames: fresh ones cost page faults.
  coverage_frame_.create(h, w, CV_32F);
  light_frame_.create(h, w, CV_32F);
  coverage_frame_.setTo(0);
  light_frame_.setTo(0);
  for (const auto& kernel : rendered) {
    const cv::Rect local = kernel.in_frame - kernel.roi.tl();
    cv::Mat c = coverage_frame_(kernel.in_frame);
    cv::Mat l = light_frame_(kernel.in_frame);
    cv::max(c, kernel.coverage(local), c);
    cv::max(l, kernel.light(local), l);
  }

  background_.copyTo(background_frame_);
  cv::Mat& background = background_frame_;
  if (p.dust > 0.0) {
    const double specks_per_cluster = 0.5 * (kDustClusterMinSpecks + kDustClusterMaxSpecks);
    const double specks_per_event =
        1.0 - kDustClusterProbability + kDustClusterProbability * specks_per_cluster;
    const uint64_t events =
        poisson(rng_, p.dust * static_cast<double>(w) * h / 10000.0 / specks_per_event);
    for (uint64_t e = 0; e < events; ++e) {
      const cv::Point2d centre(uniform(rng_, 0.0, w), uniform(rng_, 0.0, h));
      // Areas log-uniform: many tiny specks, a few larger ones.
      if (uniform01(rng_) < kDustClusterProbability) {
        const int specks = uniform_int(rng_, kDustClusterMinSpecks, kDustClusterMaxSpecks);
        for (int s = 0; s < specks; ++s) {
          const cv::Point2d offset(uniform(rng_, -kDustClusterRadiusPx, kDustClusterRadiusPx),
                                   uniform(rng_, -kDustClusterRadiusPx, kDustClusterRadiusPx));
          const double area =
              kDustMinAreaPx *
              std::exp(uniform01(rng_) * std::log(kDustClusterSpeckMaxAreaPx / kDustMinAreaPx));
          draw_dust(background, kernel_illumination_, p, rng_,
                    dust_polygon(rng_, centre + offset, area), fine_scratch_);
        }
      } else {
        const double area =
            kDustMinAreaPx * std::exp(uniform01(rng_) * std::log(kDustMaxAreaPx / kDustMinAreaPx));
        draw_dust(background, kernel_illumination_, p, rng_, dust_polygon(rng_, centre, area),
                  fine_scratch_);
      }
    }
  }

  // pixel = background * (1 - c) + kernel light (premultiplied by c) falling
  // off with the illumination, plus sensor noise, rounded and saturated.
  const bool noisy = p.noise > 0.0;
  if (noisy) {
    noise_frame_.create(h, w, CV_32F);
    cv::RNG noise_rng(rng_());
    noise_rng.fill(noise_frame_, cv::RNG::NORMAL, 0.0, p.noise);
  }
  result.image.create(h, w, CV_8UC1);
  // The composite's coverage is the max over kernels, so the truth mask is the
  // union of the kernels' footprints: what the image shows above half contrast.
  const bool mask = p.render_truth_mask;
  if (mask) result.truth_mask.create(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    const float* b = background.ptr<float>(y);
    const float* c = coverage_frame_.ptr<float>(y);
    const float* l = light_frame_.ptr<float>(y);
    const float* f = kernel_illumination_.ptr<float>(y);
    const float* n = noisy ? noise_frame_.ptr<float>(y) : nullptr;
    uint8_t* out = result.image.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const float value = b[x] * (1.0f - c[x]) + l[x] * f[x] + (noisy ? n[x] : 0.0f);
      out[x] = cv::saturate_cast<uint8_t>(value);
    }
    if (mask) {
      uint8_t* m = result.truth_mask.ptr<uint8_t>(y);
      for (int x = 0; x < w; ++x) m[x] = c[x] >= 0.5f ? 255 : 0;
    }
  }
  result.kernels = std::move(truths);
  return result;
}

}  // namespace rice::sim
