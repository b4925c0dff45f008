#include "real_kernel_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "../stats/median.h"
#include "chute_frame.h"
#include "contact_placement.h"
#include "raster.h"
#include "sim_random.h"
#include "core/math_constants.h"

namespace rice::sim {

namespace {


// The dust and noise draw from a stream apart from the kernels', whose count
// depends on the frame's size in pixels: the kernels stay the same at any scale.
constexpr uint64_t kFrameStream = 0x6672616d65ULL;  // "frame"

// Per-kernel brightness spread, as the synthetic scene's (chute_sim.cpp).
constexpr double kKernelGainSd = 0.02;

// Centres are placed this much beyond half the longest kernel outside the frame.
constexpr double kExtraMarginMm = 0.2;

// A kept piece's mean area per head kernel's: the cut fractions are uniform
// in [1/4, 3/4], so the kept length is half the parent's on average.
constexpr double kMeanPieceAreaShare = 0.5;

// The placed kernel: patch pixel (continuous coordinates, pixel (u, v)
// covering [u, u+1)) to frame pixel, q = centre + scale * R * F * (p - pivot).
struct Placement {
  cv::Point2d centre;
  double scale = 1.0;
  double angle = 0.0;
  bool flip = false;  // the kernel seen from its other side
  cv::Point2d pivot;
  cv::Point2d map(const cv::Point2d& p) const {
    const double x = p.x - pivot.x;
    const double y = (flip ? -1.0 : 1.0) * (p.y - pivot.y);
    const double c = std::cos(angle), s = std::sin(angle);
    return {centre.x + scale * (c * x - s * y), centre.y + scale * (s * x + c * y)};
  }
};

// A patch (photo pixels) placed in the frame: its region of interest, and
// each patch map warped bilinearly at supersample x the frame's resolution
// and area-averaged down to it.
class PatchWarp {
 public:
  PatchWarp(const cv::Size& patch, const Placement& placement, int supersample) : supersample_(supersample) {
    const std::vector<cv::Point2d> corners = {
        placement.map({0, 0}), placement.map({double(patch.width), 0}),
        placement.map({double(patch.width), double(patch.height)}), placement.map({0, double(patch.height)})};
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const auto& c : corners) {
      x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    }
    roi_ = cv::Rect(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1, 0, 0);
    roi_.width = static_cast<int>(std::ceil(x1)) + 1 - roi_.x;
    roi_.height = static_cast<int>(std::ceil(y1)) + 1 - roi_.y;
    // Index coordinates (pixel centres at integers) of the fine grid from the
    // patch's: f = s * (map(p + 0.5) - roi.tl) - 0.5.
    const double s = supersample;
    const cv::Point2d o = placement.map({0.5, 0.5});
    const cv::Point2d ex = placement.map({1.5, 0.5}) - o;
    const cv::Point2d ey = placement.map({0.5, 1.5}) - o;
    to_fine_ = cv::Matx23d(s * ex.x, s * ey.x, s * (o.x - roi_.x) - 0.5,  //
                           s * ex.y, s * ey.y, s * (o.y - roi_.y) - 0.5);
  }
  const cv::Rect& roi() const { return roi_; }
  cv::Mat operator()(const cv::Mat& patch_map) const {
    cv::Mat fine, out;
    cv::warpAffine(patch_map, fine, cv::Mat(to_fine_), cv::Size(roi_.width * supersample_, roi_.height * supersample_),
                   cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::resize(fine, out, roi_.size(), 0, 0, cv::INTER_AREA);
    return out;
  }
  // Two maps of the same patch at once, as the two channels of one image:
  // the warp's coordinates are computed once, and each channel's values are
  // those operator() gives it alone.
  void operator()(const cv::Mat& first, const cv::Mat& second, cv::Mat& first_out, cv::Mat& second_out) const {
    cv::Mat both, fine, out;
    cv::merge(std::vector<cv::Mat>{first, second}, both);
    cv::warpAffine(both, fine, cv::Mat(to_fine_), cv::Size(roi_.width * supersample_, roi_.height * supersample_),
                   cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::resize(fine, out, roi_.size(), 0, 0, cv::INTER_AREA);
    std::vector<cv::Mat> channels;
    cv::split(out, channels);
    first_out = channels[0];
    second_out = channels[1];
  }

 private:
  int supersample_;
  cv::Rect roi_;
  cv::Matx23d to_fine_;
};

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

void photo_share_and_light(const PhotoKernel& photo, const cv::Mat& mask, const cv::Mat& keep, double level,
                           bool photo_rim, int rim_px, cv::Mat& share, cv::Mat& light) {
  if (!photo_rim) {
    mask.convertTo(share, CV_32F, 1.0 / 255.0);
    photo.grey.convertTo(light, CV_32F, level / std::max(photo.kernel_grey, 1.0));
    light = light.mul(share);
    return;
  }
  const double excess = std::max(photo.kernel_grey - photo.background_grey, 1.0);
  cv::Mat above;  // the grey's excess over the photo's background, in kernel excesses
  photo.grey.convertTo(above, CV_32F, 1.0 / excess, -photo.background_grey / excess);
  above = cv::max(above, 0.0);
  cv::Mat window;
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rim_px + 1, 2 * rim_px + 1));
  cv::dilate(mask, window, disc);
  if (!keep.empty()) {
    cv::bitwise_and(window, keep, window);
    window.setTo(0, (photo.mask != 0) & (mask == 0));  // crumbs a jagged break left beside the piece
  }
  cv::Mat interior;
  cv::erode(mask, interior, cv::Mat());
  share = cv::min(above, 1.0);
  share.setTo(0.0f, window == 0);
  share.setTo(1.0f, interior != 0);
  light = above * level;
  light.setTo(0.0f, window == 0);
}

std::vector<double> parse_blend(const std::string& spec, const std::vector<std::string>& varieties) {
  std::vector<double> shares(varieties.size(), 0.0);
  if (spec.empty()) {
    std::fill(shares.begin(), shares.end(), varieties.empty() ? 0.0 : 1.0 / varieties.size());
    return shares;
  }
  std::string known;
  for (const auto& v : varieties) known += (known.empty() ? "" : ", ") + v;
  size_t begin = 0;
  while (begin <= spec.size()) {
    const size_t end = std::min(spec.find(',', begin), spec.size());
    const std::string item = spec.substr(begin, end - begin);
    const size_t colon = item.rfind(':');
    require(colon != std::string::npos && colon > 0,
            "blend: '" + item + "' is not VARIETY:SHARE (e.g. \"Basmati:0.5,Karacadag:0.5\")");
    const std::string name = item.substr(0, colon);
    const std::string number = item.substr(colon + 1);
    char* stop = nullptr;
    const double share = std::strtod(number.c_str(), &stop);
    require(!number.empty() && *stop == '\0' && std::isfinite(share) && share >= 0.0,
            "blend: the share of " + name + " ('" + number + "') must be a number >= 0");
    const auto it = std::find(varieties.begin(), varieties.end(), name);
    require(it != varieties.end(), "blend: unknown variety '" + name + "' (known: " + known + ")");
    shares[static_cast<size_t>(it - varieties.begin())] += share;
    begin = end + 1;
  }
  double total = 0.0;
  for (double s : shares) total += s;
  require(total > 0.0, "blend: the shares must not all be 0");
  for (double& s : shares) s /= total;
  return shares;
}

RealKernelScene::~RealKernelScene() = default;

RealKernelScene::RealKernelScene(std::shared_ptr<const KernelPhotoSet> photos, const RealSceneParams& params,
                                 uint64_t seed)
    : photos_(std::move(photos)), params_(params), rng_(seed), frame_rng_(seed ^ kFrameStream) {
  require(photos_ != nullptr, "RealKernelScene: no photo set");
  validate(params_.frame);
  validate(params_.cut);
  require(std::isfinite(params_.kernels_pixels_per_mm) && params_.kernels_pixels_per_mm > 0.1 &&
              params_.kernels_pixels_per_mm <= 1000.0,
          "RealSceneParams.kernels_pixels_per_mm must be in (0.1, 1000]");
  require(params_.photo_rim_px >= 1 && params_.photo_rim_px <= 50, "RealSceneParams.photo_rim_px must be in [1, 50]");
  shares_ = parse_blend(params_.blend, photos_->varieties);
  kernels_of_variety_.assign(photos_->varieties.size(), {});
  for (size_t i = 0; i < photos_->kernels.size(); ++i) {
    kernels_of_variety_[static_cast<size_t>(photos_->kernels[i].variety)].push_back(static_cast<int>(i));
  }
  const double kppm = params_.kernels_pixels_per_mm;
  head_length_mm_.assign(photos_->varieties.size(), 0.0);
  for (size_t v = 0; v < kernels_of_variety_.size(); ++v) {
    std::vector<double> lengths;
    for (int k : kernels_of_variety_[v]) lengths.push_back(photos_->kernels[static_cast<size_t>(k)].truth.length_px);
    if (!lengths.empty()) head_length_mm_[v] = median_of(lengths) / kppm;
  }
  double mean_area_mm2 = 0.0;
  double longest_mm = 0.0;
  for (size_t v = 0; v < shares_.size(); ++v) {
    if (shares_[v] <= 0.0) continue;
    require(!kernels_of_variety_[v].empty(),
            "RealKernelScene: the blend asks for " + photos_->varieties[v] + " but " + photos_->folder +
                " holds no usable photo of it");
    double area = 0.0;
    for (int k : kernels_of_variety_[v]) {
      const OutlineMeasure& t = photos_->kernels[static_cast<size_t>(k)].truth;
      area += t.area_px / (kppm * kppm);
      longest_mm = std::max(longest_mm, t.length_px / kppm);
    }
    mean_area_mm2 += shares_[v] * area / kernels_of_variety_[v].size();
  }
  const double bf = params_.frame.broken_fraction;
  mean_area_mm2 *= (1.0 - bf) + bf * kMeanPieceAreaShare;
  const double ppm = params_.frame.pixels_per_mm;
  // Boolean model, as the synthetic scene: centres a Poisson process of this
  // density leave exp(-density * mean area) of the frame uncovered. In one
  // layer the kernels never overlap, so they cover density * mean area.
  const double covered_per_kernel_px = mean_area_mm2 * ppm * ppm;
  kernel_density_px_ = params_.monolayer ? params_.frame.coverage / covered_per_kernel_px
                                         : -std::log(1.0 - params_.frame.coverage) / covered_per_kernel_px;
  margin_mm_ = 0.5 * longest_mm + kExtraMarginMm;
  longest_px_ = longest_mm * ppm;
  frame_ = std::make_unique<ChuteFrame>(params_.frame);
}

SimFrame RealKernelScene::next_frame() {
  const SimParams& p = params_.frame;
  const double ppm = p.pixels_per_mm;
  const double kppm = params_.kernels_pixels_per_mm;
  const cv::Size frame_size(p.width, p.height);
  SimFrame result;
  result.index = frame_index_++;

  const double margin_px = margin_mm_ * ppm;
  const double place_w = p.width + 2.0 * margin_px;
  const double place_h = p.height + 2.0 * margin_px;
  const uint64_t candidates = poisson(rng_, kernel_density_px_ * place_w * place_h);

  std::vector<RenderedKernel> rendered;
  std::vector<KernelTruth> truths;
  std::vector<PlacedBody> bodies;  // monolayer: the kernels placed so far
  // A kernel slides at most two kernel lengths (through a kernel and past a neighbour).
  const int max_shift_px = static_cast<int>(std::ceil(2.0 * longest_px_)) + 2;
  for (uint64_t c = 0; c < candidates; ++c) {
    const int id = next_kernel_id_++;
    Placement placement;
    // Uniform shares of the placement area: the same draws at any frame scale.
    placement.centre = {-margin_px + place_w * uniform01(rng_), -margin_px + place_h * uniform01(rng_)};
    placement.angle = uniform(rng_, 0.0, 2.0 * kPi);
    placement.flip = uniform01(rng_) < 0.5;
    placement.scale = ppm / kppm;
    const double pick = uniform01(rng_);
    size_t variety = 0;
    for (double cumulative = shares_[0]; variety + 1 < shares_.size() && pick >= cumulative;) {
      cumulative += shares_[++variety];
    }
    while (shares_[variety] <= 0.0) --variety;  // rounding at the top end lands on a variety with a share
    const std::vector<int>& pool = kernels_of_variety_[variety];
    const PhotoKernel& photo =
        photos_->kernels[static_cast<size_t>(pool[static_cast<size_t>(uniform_int(rng_, 0, int(pool.size()) - 1))])];
    const bool broken = uniform01(rng_) < p.broken_fraction;
    const double gain = 1.0 + kKernelGainSd * std::clamp(standard_normal(rng_), -2.5, 2.5);

    CutKernel cut;
    if (broken) cut = cut_kernel(photo, params_.cut, rng_, params_.measure, head_length_mm_[variety] * kppm);
    const cv::Mat& mask = broken ? cut.mask : photo.mask;
    const OutlineMeasure& measure = broken ? cut.truth : photo.truth;
    placement.pivot = measure.centroid_px;

    // The kernel's own extent, its 0/1 mask, decides the footprint, touching
    // and the frame edge; its halo (photo_rim) is light, not kernel.
    const PatchWarp warp(mask.size(), placement, p.supersample);
    cv::Mat body;
    mask.convertTo(body, CV_32F, 1.0 / 255.0);
    RenderedKernel kernel;
    kernel.roi = warp.roi();
    kernel.coverage = warp(body);
    cv::Point shift(0, 0);
    if (params_.monolayer) {
      PlacedBody placed{kernel.roi, kernel.coverage >= 0.5f, placement.centre};
      if (!contact_shift(placed, bodies, placement.angle, max_shift_px, &shift)) continue;  // no room nearby
      placed.roi += shift;
      placed.centre += cv::Point2d(shift);
      kernel.roi += shift;
      bodies.push_back(std::move(placed));
    }
    if (!place_in_frame(kernel, frame_size)) continue;

    KernelTruth truth;
    truth.id = id;
    truth.length_mm = measure.length_px / kppm;
    truth.width_mm = measure.width_px / kppm;
    truth.area_mm2 = measure.area_px / (kppm * kppm);
    // The standards' definition: under 3/4 of the variety's whole kernel.
    truth.broken = truth.length_mm < 0.75 * head_length_mm_[variety];
    truth.parent_length_mm = broken ? cut.parent_length_px / kppm : 0.0;
    truth.break_type = broken ? static_cast<int>(cut.spec.type) : -1;
    truth.variety = static_cast<int>(variety);
    truth.centroid_px = placement.centre + cv::Point2d(shift);
    const cv::Point2d axis = placement.map(measure.end1) - placement.map(measure.end0);
    truth.angle_rad = std::fmod(std::atan2(axis.y, axis.x) + 2.0 * kPi, kPi);
    if (truth.angle_rad >= kPi) truth.angle_rad = 0.0;  // rounding of fmod just below pi
    const cv::Rect local = kernel.in_frame - kernel.roi.tl();
    const bool partly_outside = cv::sum(kernel.coverage)[0] - cv::sum(kernel.coverage(local))[0] > 1e-4;
    truth.status = (partly_outside || footprint_on_frame_border(kernel, frame_size)) ? TruthStatus::edge
                                                                                    : TruthStatus::single;
    cv::Mat keep;
    if (broken && params_.photo_rim) {
      keep = cv::Mat::zeros(mask.size(), CV_8UC1);
      fill_polygon(keep, kept_side(photo.truth, cut.spec));
      keep *= 255;
    }
    cv::Mat share, light;
    photo_share_and_light(photo, mask, keep, gain * p.kernel_level, params_.photo_rim, params_.photo_rim_px, share,
                          light);
    if (params_.photo_rim)
      warp(share, light, kernel.coverage, kernel.light);  // otherwise share is body
    else
      kernel.light = warp(light);
    truths.push_back(truth);
    rendered.push_back(std::move(kernel));
  }

  const std::vector<bool> touching = touching_kernels(rendered);
  for (size_t i = 0; i < truths.size(); ++i) {
    if (touching[i] && truths[i].status == TruthStatus::single) truths[i].status = TruthStatus::touching;
  }
  frame_->compose(rendered, frame_rng_, result);
  result.kernels = std::move(truths);
  return result;
}

}  // namespace rice::sim
