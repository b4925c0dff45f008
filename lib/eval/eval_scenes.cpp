#include "eval_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/kernel_outline.h"
#include "core/math_constants.h"

namespace rice {

namespace {

constexpr int kSupersample = 4;
constexpr double kRimDepthMm = 0.15;  // as the simulator
constexpr double kPixelsPerMmForRim = 12.0;
constexpr double kDustCorrelationPx = 2.0;
constexpr int kRoiMarginPx = 6;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

bool level_ok(double v) { return std::isfinite(v) && v >= 0.0 && v <= 255.0; }

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0));
}

// A normal deviate by Box-Muller from our own uniforms (same on every platform).
double normal(std::mt19937_64& rng) {
  const double u = uniform(rng, 1e-12, 1.0);
  const double v = uniform(rng, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
}

// Relative light at pixel (x, y): 1 - falloff * r^2, r = 1 at the corners.
cv::Mat falloff_map(cv::Size frame, double falloff) {
  cv::Mat map(frame, CV_32F);
  const double cx = 0.5 * frame.width;
  const double cy = 0.5 * frame.height;
  const double corner_sq = cx * cx + cy * cy;
  for (int y = 0; y < frame.height; ++y) {
    float* m = map.ptr<float>(y);
    for (int x = 0; x < frame.width; ++x) {
      const double dx = x + 0.5 - cx;
      const double dy = y + 0.5 - cy;
      m[x] = static_cast<float>(1.0 - falloff * (dx * dx + dy * dy) / corner_sq);
    }
  }
  return map;
}

// Sets to 1 the pixels of mask whose centres (u + 0.5, v + 0.5) lie inside the
// polygon (even-odd rule): unbiased, unlike cv::fillPoly, which also paints
// the pixels the edges cross (+1.8 % area on these kernels at 4x).
void fill_polygon_by_centres(cv::Mat& mask, const std::vector<cv::Point2d>& polygon) {
  std::vector<double> crossings;
  const size_t n = polygon.size();
  for (int row = 0; row < mask.rows; ++row) {
    const double y = row + 0.5;
    crossings.clear();
    for (size_t i = 0; i < n; ++i) {
      const cv::Point2d& a = polygon[i];
      const cv::Point2d& b = polygon[(i + 1) % n];
      if ((a.y <= y) == (b.y <= y)) continue;  // half open: a shared vertex counts once
      crossings.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    uint8_t* out = mask.ptr<uint8_t>(row);
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const int begin = std::max(0, static_cast<int>(std::ceil(crossings[k] - 0.5)));
      const int end = std::min(mask.cols, static_cast<int>(std::ceil(crossings[k + 1] - 0.5)));
      for (int c = begin; c < end; ++c) out[c] = 1;
    }
  }
}

}  // namespace

std::vector<std::vector<cv::Point2d>> make_eval_kernels(int count, double pixels_per_mm, uint64_t seed) {
  require(count >= 1, "make_eval_kernels: count must be >= 1");
  require(std::isfinite(pixels_per_mm) && pixels_per_mm > 0.0, "make_eval_kernels: pixels_per_mm must be > 0");
  std::mt19937_64 rng(seed);
  std::vector<std::vector<cv::Point2d>> kernels;
  for (int i = 0; i < count; ++i) {
    sim::HeadShape shape;
    shape.blunt_end_exponent = uniform(rng, 2.6, 3.0);
    shape.germ_end_exponent = uniform(rng, 2.2, 2.4);
    shape.dorsal_bulge = uniform(rng, 0.03, 0.09);
    shape.germ_bevel = uniform(rng, 0.14, 0.26);
    const double length = 6.6 + 0.25 * std::clamp(normal(rng), -2.5, 2.5);
    const double width = 2.0 + 0.1 * std::clamp(normal(rng), -2.5, 2.5);
    sim::Outline outline;
    if (i % 4 == 3) {
      sim::FragmentSpec spec;
      spec.length_fraction = uniform(rng, 0.45, 0.7);
      spec.germ_side_share = uniform(rng, 0.0, 1.0) < 0.5 ? 0.0 : 1.0;
      spec.germ_cut_tilt_rad = uniform(rng, -0.3, 0.3);
      spec.cut_roughness_mm = 0.02;
      outline = sim::broken_outline(length, width, spec, rng, shape).outline;
    } else {
      outline = sim::head_outline(length, width, shape);
    }
    const double angle = uniform(rng, 0.0, kPi);
    const double ca = std::cos(angle);
    const double sa = std::sin(angle);
    const cv::Point2d centroid = sim::polygon_centroid(outline);
    std::vector<cv::Point2d> polygon;
    for (const cv::Point2d& v : outline) {
      const double x = (v.x - centroid.x) * pixels_per_mm;
      const double y = (v.y - centroid.y) * pixels_per_mm;
      polygon.emplace_back(ca * x - sa * y, sa * x + ca * y);
    }
    kernels.push_back(std::move(polygon));
  }
  return kernels;
}

EvalScene render_eval_scene(const std::vector<std::vector<cv::Point2d>>& kernels_px, const EvalSceneSpec& spec) {
  require(spec.frame.width >= 16 && spec.frame.height >= 16 && spec.frame.width <= 32768 && spec.frame.height <= 32768,
          "EvalSceneSpec.frame must be 16..32768 px on each side");
  require(!kernels_px.empty() && kernels_px.size() <= 9, "render_eval_scene: 1 to 9 kernels (a 3x3 formation)");
  require(
      std::isfinite(spec.illumination_falloff) && spec.illumination_falloff >= 0.0 && spec.illumination_falloff <= 1.0,
      "EvalSceneSpec.illumination_falloff must be in [0, 1]");
  require(level_ok(spec.background_level) && level_ok(spec.kernel_level) && level_ok(spec.rim_level),
          "EvalSceneSpec background, kernel and rim levels must be grey levels in [0, 255]");
  require(std::isfinite(spec.foreground_mean) && spec.foreground_mean >= 0.0 && spec.foreground_mean <= 255.0,
          "EvalSceneSpec.foreground_mean must be in [0, 255] (0: use kernel_level)");
  require(std::isfinite(spec.noise_sd) && spec.noise_sd >= 0.0, "EvalSceneSpec.noise_sd must be >= 0");
  require(std::isfinite(spec.spacing_px) && spec.spacing_px > 0.0, "EvalSceneSpec.spacing_px must be > 0");
  for (const DustLayer& layer : spec.dust_layers) {
    require(level_ok(layer.mean) && std::isfinite(layer.sd) && layer.sd >= 0.0,
            "EvalSceneSpec.dust_layers: mean in [0, 255] and sd >= 0");
  }
  const cv::Rect frame(0, 0, spec.frame.width, spec.frame.height);
  const cv::Mat kernel_light = falloff_map(spec.frame, spec.illumination_falloff);
  const cv::Mat background_light = falloff_map(spec.frame, 0.5 * spec.illumination_falloff);

  // Coverage and unit light (body 1, rim up to rim/kernel) of each kernel.
  cv::Mat coverage = cv::Mat::zeros(spec.frame, CV_32F);
  cv::Mat unit_light = cv::Mat::zeros(spec.frame, CV_32F);  // premultiplied by coverage
  const double rim_gain = spec.kernel_level > 0.0 ? (spec.rim_level - spec.kernel_level) / spec.kernel_level : 0.0;
  const double rim_depth_fine = kRimDepthMm * kPixelsPerMmForRim * kSupersample;
  std::vector<cv::Rect> boxes;
  const std::vector<cv::Point2d> formations =
      spec.formation_centres.empty() ? std::vector<cv::Point2d>{spec.formation_centre} : spec.formation_centres;
  for (size_t drawn = 0; drawn < formations.size() * kernels_px.size(); ++drawn) {
    const size_t i = drawn % kernels_px.size();
    const cv::Point2d centre =
        formations[drawn / kernels_px.size()] + spec.jitter_px +
        cv::Point2d((static_cast<int>(i % 3) - 1) * spec.spacing_px, (static_cast<int>(i / 3) - 1) * spec.spacing_px);
    double x_min = 1e300, y_min = 1e300, x_max = -1e300, y_max = -1e300;
    for (const cv::Point2d& v : kernels_px[i]) {
      x_min = std::min(x_min, v.x + centre.x);
      x_max = std::max(x_max, v.x + centre.x);
      y_min = std::min(y_min, v.y + centre.y);
      y_max = std::max(y_max, v.y + centre.y);
    }
    const cv::Rect box(static_cast<int>(std::floor(x_min)) - 2, static_cast<int>(std::floor(y_min)) - 2,
                       static_cast<int>(std::ceil(x_max) - std::floor(x_min)) + 4,
                       static_cast<int>(std::ceil(y_max) - std::floor(y_min)) + 4);
    require((box & frame) == box && box.x >= kRoiMarginPx && box.y >= kRoiMarginPx &&
                box.br().x + kRoiMarginPx <= frame.width && box.br().y + kRoiMarginPx <= frame.height,
            "render_eval_scene: kernel " + std::to_string(i) + " of formation " +
                std::to_string(drawn / kernels_px.size()) + " is not inside the frame");
    // No kernel in another's region of interest (its box grown by the margin), or the scores would mix them.
    const cv::Rect roi(box.x - kRoiMarginPx, box.y - kRoiMarginPx, box.width + 2 * kRoiMarginPx,
                       box.height + 2 * kRoiMarginPx);
    for (const cv::Rect& other : boxes) {
      require((roi & other).area() == 0, "render_eval_scene: kernel " + std::to_string(i) + " of formation " +
                                             std::to_string(drawn / kernels_px.size()) +
                                             " overlaps another kernel (spacing or formation centres too close)");
    }
    // Fine mask at 4x: the fine pixels whose centres are inside the polygon.
    std::vector<cv::Point2d> fine_polygon;
    for (const cv::Point2d& v : kernels_px[i]) {
      fine_polygon.emplace_back((v.x + centre.x - box.x) * kSupersample, (v.y + centre.y - box.y) * kSupersample);
    }
    cv::Mat fine = cv::Mat::zeros(box.height * kSupersample, box.width * kSupersample, CV_8UC1);
    fill_polygon_by_centres(fine, fine_polygon);
    cv::Mat depth;
    cv::distanceTransform(fine, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    cv::Mat fine_light(fine.size(), CV_32F);
    for (int r = 0; r < fine.rows; ++r) {
      const uint8_t* m = fine.ptr<uint8_t>(r);
      const float* d = depth.ptr<float>(r);
      float* l = fine_light.ptr<float>(r);
      for (int c = 0; c < fine.cols; ++c) {
        const double rim = std::max(0.0, 1.0 - d[c] / rim_depth_fine);
        l[c] = m[c] ? static_cast<float>(1.0 + rim_gain * rim) : 0.0f;
      }
    }
    cv::Mat fine_float;
    fine.convertTo(fine_float, CV_32F);
    cv::Mat kernel_coverage;
    cv::Mat kernel_unit_light;
    cv::resize(fine_float, kernel_coverage, box.size(), 0, 0, cv::INTER_AREA);
    cv::resize(fine_light, kernel_unit_light, box.size(), 0, 0, cv::INTER_AREA);
    cv::Mat c = coverage(box);
    cv::Mat l = unit_light(box);
    cv::max(c, kernel_coverage, c);
    cv::max(l, kernel_unit_light, l);
    boxes.push_back(box);
  }
  cv::multiply(unit_light, kernel_light, unit_light);

  EvalScene scene;
  cv::compare(coverage, 0.5, scene.truth_mask, cv::CMP_GE);
  double level = spec.kernel_level;
  if (spec.foreground_mean > 0.0) {
    // Unit light averaged over the truth pixels; the background's share of the
    // edge pixels is small (coverage >= 0.5 there) and left out of the scale.
    const double unit_mean = cv::mean(unit_light, scene.truth_mask)[0];
    level = unit_mean > 0.0 ? spec.foreground_mean / unit_mean : spec.kernel_level;
  }

  // The plate: its clean level and the dust textures, lit by the stray light.
  cv::Mat plate(spec.frame, CV_32F, cv::Scalar(spec.background_level));
  for (size_t layer = 0; layer < spec.dust_layers.size(); ++layer) {
    cv::Mat texture(spec.frame, CV_32F);
    cv::RNG rng(spec.dust_seed * 7919 + layer + 1);
    rng.fill(texture, cv::RNG::NORMAL, 0.0, 1.0);
    cv::GaussianBlur(texture, texture, cv::Size(0, 0), kDustCorrelationPx);
    cv::Scalar mean, sd;
    cv::meanStdDev(texture, mean, sd);
    texture =
        (texture - mean[0]) * (spec.dust_layers[layer].sd / std::max(sd[0], 1e-12)) + spec.dust_layers[layer].mean;
    cv::max(texture, 0.0, texture);
    plate += texture;
  }
  cv::multiply(plate, background_light, plate);

  cv::Mat noise(spec.frame, CV_32F, cv::Scalar(0));
  if (spec.noise_sd > 0.0) {
    cv::RNG rng(spec.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, spec.noise_sd);
  }
  cv::Mat one_minus_coverage = 1.0 - coverage;
  cv::Mat value = plate.mul(one_minus_coverage) + unit_light * level + noise;
  value.convertTo(scene.image, CV_8UC1);  // rounds and saturates

  cv::Mat background_mask;
  cv::bitwise_not(scene.truth_mask, background_mask);
  scene.foreground_mean = cv::mean(scene.image, scene.truth_mask)[0];
  scene.background_mean = cv::mean(scene.image, background_mask)[0];
  for (const cv::Rect& box : boxes) {
    scene.kernel_rois.push_back(cv::Rect(box.x - kRoiMarginPx, box.y - kRoiMarginPx, box.width + 2 * kRoiMarginPx,
                                         box.height + 2 * kRoiMarginPx) &
                                frame);
  }
  return scene;
}

}  // namespace rice
