#include "chute_frame.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "raster.h"
#include "sim_random.h"
#include "core/math_constants.h"

namespace rice::sim {

namespace {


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

// Dirt stuck on the glass (rig_fault.h): discs that scatter the strobe's
// light like a kernel's body, composited as kernels are (the brighter wins).
void draw_dirt(const std::vector<DirtSpot>& dirt, double level, int supersample, cv::Mat& coverage_frame,
               cv::Mat& light_frame, cv::Mat& scratch) {
  constexpr int kVertices = 48;
  const cv::Rect frame(0, 0, coverage_frame.cols, coverage_frame.rows);
  for (const DirtSpot& spot : dirt) {
    std::vector<cv::Point2d> disc;
    for (int i = 0; i < kVertices; ++i) {
      const double a = 2.0 * CV_PI * i / kVertices;
      disc.emplace_back(spot.centre_px.x + spot.radius_px * std::cos(a), spot.centre_px.y + spot.radius_px * std::sin(a));
    }
    const cv::Rect roi = pixel_bounds(disc, 1);
    const cv::Rect in_frame = roi & frame;
    if (in_frame.empty()) continue;
    const cv::Mat coverage = coverage_map(disc, roi, supersample, scratch);
    const cv::Rect local = in_frame - roi.tl();
    cv::Mat c = coverage_frame(in_frame), l = light_frame(in_frame);
    cv::max(c, coverage(local), c);
    cv::max(l, coverage(local) * level, l);
  }
}

}  // namespace

bool place_in_frame(RenderedKernel& kernel, const cv::Size& frame_size) {
  kernel.in_frame = kernel.roi & cv::Rect(cv::Point(0, 0), frame_size);
  if (kernel.in_frame.empty()) return false;
  const cv::Rect local = kernel.in_frame - kernel.roi.tl();
  if (cv::countNonZero(kernel.coverage(local) > 0.0f) == 0) return false;  // not in view
  kernel.footprint = cv::Mat::zeros(kernel.roi.size(), CV_8UC1);
  cv::Mat footprint_in_frame = kernel.footprint(local);
  cv::compare(kernel.coverage(local), 0.5, footprint_in_frame, cv::CMP_GE);
  return true;
}

bool footprint_on_frame_border(const RenderedKernel& kernel, const cv::Size& frame_size) {
  const int w = frame_size.width;
  const int h = frame_size.height;
  const cv::Rect& f = kernel.in_frame;
  auto any_on = [&](const cv::Rect& image_rect) {
    return cv::countNonZero(kernel.footprint(image_rect - kernel.roi.tl())) > 0;
  };
  return (f.x == 0 && any_on(cv::Rect(0, f.y, 1, f.height))) ||
         (f.y == 0 && any_on(cv::Rect(f.x, 0, f.width, 1))) ||
         (f.x + f.width == w && any_on(cv::Rect(w - 1, f.y, 1, f.height))) ||
         (f.y + f.height == h && any_on(cv::Rect(f.x, h - 1, f.width, 1)));
}

// The ROIs carry a one-pixel empty margin, so the dilation stays inside them.
std::vector<bool> touching_kernels(const std::vector<RenderedKernel>& rendered) {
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
  return touching;
}

ChuteFrame::ChuteFrame(const SimParams& params) : params_(params) {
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
  // Allocated now, so that the first frame is not the slow one.
  coverage_frame_ = cv::Mat::zeros(h, w, CV_32F);
  light_frame_ = cv::Mat::zeros(h, w, CV_32F);
  background_frame_ = background_.clone();
  if (params_.noise > 0.0) noise_frame_ = cv::Mat::zeros(h, w, CV_32F);
}

void ChuteFrame::compose(const std::vector<RenderedKernel>& rendered, std::mt19937_64& rng,
                         SimFrame& result, const RigFaultState* fault) {
  const SimParams& p = params_;
  const int w = p.width;
  const int h = p.height;
  // Composite: where kernels overlap, the brighter wins.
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
  if (fault) draw_dirt(fault->dirt, fault->dirt_level, p.supersample, coverage_frame_, light_frame_, fine_scratch_);

  background_.copyTo(background_frame_);
  cv::Mat& background = background_frame_;
  if (p.dust > 0.0) {
    const double specks_per_cluster = 0.5 * (kDustClusterMinSpecks + kDustClusterMaxSpecks);
    const double specks_per_event =
        1.0 - kDustClusterProbability + kDustClusterProbability * specks_per_cluster;
    const uint64_t events =
        poisson(rng, p.dust * static_cast<double>(w) * h / 10000.0 / specks_per_event);
    for (uint64_t e = 0; e < events; ++e) {
      // One draw per statement (the order of a call's arguments is
      // unspecified: target_render.cpp); y first keeps GCC's frames.
      const double centre_y = uniform(rng, 0.0, h);
      const cv::Point2d centre(uniform(rng, 0.0, w), centre_y);
      // Areas log-uniform: many tiny specks, a few larger ones.
      if (uniform01(rng) < kDustClusterProbability) {
        const int specks = uniform_int(rng, kDustClusterMinSpecks, kDustClusterMaxSpecks);
        for (int s = 0; s < specks; ++s) {
          const double offset_y = uniform(rng, -kDustClusterRadiusPx, kDustClusterRadiusPx);
          const cv::Point2d offset(uniform(rng, -kDustClusterRadiusPx, kDustClusterRadiusPx), offset_y);
          const double area =
              kDustMinAreaPx *
              std::exp(uniform01(rng) * std::log(kDustClusterSpeckMaxAreaPx / kDustMinAreaPx));
          draw_dust(background, kernel_illumination_, p, rng,
                    dust_polygon(rng, centre + offset, area), fine_scratch_);
        }
      } else {
        const double area =
            kDustMinAreaPx * std::exp(uniform01(rng) * std::log(kDustMaxAreaPx / kDustMinAreaPx));
        draw_dust(background, kernel_illumination_, p, rng, dust_polygon(rng, centre, area),
                  fine_scratch_);
      }
    }
  }

  // pixel = background * (1 - c) + kernel light (premultiplied by c) falling
  // off with the illumination, plus sensor noise, rounded and saturated.
  const bool noisy = p.noise > 0.0;
  if (noisy) {
    noise_frame_.create(h, w, CV_32F);
    cv::RNG noise_rng(rng());
    noise_rng.fill(noise_frame_, cv::RNG::NORMAL, 0.0, p.noise);
  }
  if (fault && fault->blur_sigma_px > 0.0) {
    // Out of focus: the optics blur the scene, then the sensor adds its noise.
    optics_frame_.create(h, w, CV_32F);
    for (int y = 0; y < h; ++y) {
      const float* b = background.ptr<float>(y);
      const float* c = coverage_frame_.ptr<float>(y);
      const float* l = light_frame_.ptr<float>(y);
      const float* f = kernel_illumination_.ptr<float>(y);
      float* o = optics_frame_.ptr<float>(y);
      for (int x = 0; x < w; ++x) o[x] = b[x] * (1.0f - c[x]) + l[x] * f[x];
    }
    cv::GaussianBlur(optics_frame_, optics_frame_, cv::Size(0, 0), fault->blur_sigma_px, fault->blur_sigma_px,
                     cv::BORDER_REPLICATE);
    if (noisy) optics_frame_ += noise_frame_;
    optics_frame_.convertTo(result.image, CV_8U);  // rounded and saturated
    if (p.render_truth_mask) cv::compare(coverage_frame_, 0.5, result.truth_mask, cv::CMP_GE);
    return;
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
}

}  // namespace rice::sim
