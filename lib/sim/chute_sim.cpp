#include "chute_sim.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "chute_frame.h"
#include "kernel_outline.h"
#include "raster.h"
#include "sim_random.h"
#include "core/math_constants.h"

namespace rice::sim {

namespace {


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

void render_kernel(RenderedKernel& kernel, const std::vector<cv::Point2d>& polygon_px, const SimParams& params,
                   double gain, cv::Mat& scratch) {
  kernel.coverage = coverage_map(polygon_px, kernel.roi, params.supersample, scratch);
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
  frame_ = std::make_shared<ChuteFrame>(params_);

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

  rim_weight_table();  // built now, so that the first frame is not the slow one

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
  const uint64_t candidates = poisson(rng_, fault_.feed_scale * kernel_density_px_ * place_area_px);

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
    std::vector<cv::Point2d> polygon_px;  // as seen
    polygon_px.reserve(outline.size());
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
        polygon_px.emplace_back(cx + ca * seen_x - sa * y, cy + sa * seen_x + ca * y);
      }
    } else {
      // Plane mm through the lens; +0.5: the lens has pixel centres at integers, the rasteriser at +0.5.
      for (const auto& v : outline) {
        const double x = mirror_x ? -v.x : v.x;
        const double y = mirror_y ? -v.y : v.y;
        flat_polygon_mm.emplace_back(cx + ca * x - sa * y, cy + sa * x + ca * y);
        const double seen_x = x * foreshortening;
        polygon_px.push_back(lens_->to_px({cx + ca * seen_x - sa * y, cy + sa * seen_x + ca * y}) +
                                    cv::Point2d(0.5, 0.5));
      }
    }
    kernel.roi = pixel_bounds(polygon_px, 1);
    if ((kernel.roi & frame).empty()) continue;
    render_kernel(kernel, polygon_px, p, gain * fault_.light_scale, fine_scratch_);
    if (!place_in_frame(kernel, frame.size())) continue;

    KernelTruth truth;
    truth.id = next_kernel_id_++;
    // Measured on the placed polygon, so that length and angle come from the
    // same caliper; a rotation and a scale change them by rounding only.
    const FeretMeasure feret_px = lens_ ? feret_measure(flat_polygon_mm) : feret_measure(flat_polygon_px);
    truth.length_mm = lens_ ? feret_px.length : feret_px.length / ppm;
    truth.width_mm = lens_ ? feret_px.width : feret_px.width / ppm;
    truth.area_mm2 = polygon_area(outline);
    truth.broken = broken;
    truth.centroid_px = polygon_centroid(polygon_px);
    truth.tilt_rad = tilt;
    truth.angle_rad = std::fmod(feret_px.angle_rad + 2.0 * kPi, kPi);
    if (truth.angle_rad >= kPi) truth.angle_rad = 0.0;  // rounding of fmod just below pi

    bool cut_by_frame = false;
    for (const auto& v : polygon_px) {
      if (v.x < 0.0 || v.y < 0.0 || v.x > w || v.y > h) cut_by_frame = true;
    }
    if (footprint_on_frame_border(kernel, frame.size())) cut_by_frame = true;
    truth.status = cut_by_frame ? TruthStatus::edge : TruthStatus::single;

    truths.push_back(truth);
    rendered.push_back(std::move(kernel));
  }

  const std::vector<bool> touching = touching_kernels(rendered);
  for (size_t i = 0; i < truths.size(); ++i) {
    if (touching[i] && truths[i].status == TruthStatus::single) {
      truths[i].status = TruthStatus::touching;
    }
  }

  frame_->compose(rendered, rng_, result, &fault_);
  result.kernels = std::move(truths);
  return result;
}

}  // namespace rice::sim
