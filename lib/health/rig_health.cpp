#include "rig_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "background_level.h"
#include "kernel_brightness.h"

namespace rice {

namespace {

constexpr const char* kCodeOrder[] = {"light_drift", "focus_drift", "glass_dirt",
                                     "feed_dense",  "no_kernels",  "frame_drops"};

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buffer[320];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

}  // namespace

void validate(const RigHealthParams& p) {
  if (!(p.max_light_drift > 0.0 && p.max_light_drift < 1.0))
    throw std::invalid_argument("RigHealthParams.max_light_drift must be in (0, 1)");
  if (!(p.max_edge_width_ratio > 1.0)) throw std::invalid_argument("RigHealthParams.max_edge_width_ratio must be > 1");
  if (!(p.max_touching_share > 0.0 && p.max_touching_share < 1.0))
    throw std::invalid_argument("RigHealthParams.max_touching_share must be in (0, 1)");
  if (p.no_kernels_frames < 1) throw std::invalid_argument("RigHealthParams.no_kernels_frames must be >= 1");
  if (!(p.min_kernel_contrast_share >= 0.0 && p.min_kernel_contrast_share < 1.0))
    throw std::invalid_argument("RigHealthParams.min_kernel_contrast_share must be in [0, 1)");
  if (p.max_edge_kernels_per_frame < 0)
    throw std::invalid_argument("RigHealthParams.max_edge_kernels_per_frame must be >= 0");
}

RigHealth::RigHealth(const RigHealthParams& params)
    : params_((validate(params), params)),
      brightness_(params.brightness),
      edge_(params.edge),
      background_(params.background),
      static_objects_(params.static_objects),
      feed_(params.feed),
      gaps_(params.gaps) {}

FrameHealth RigHealth::update(const HealthFrameInput& in) {
  const RigHealthParams& p = params_;
  FrameHealth h;
  h.frame = in.counter >= 0 ? static_cast<uint64_t>(in.counter) : in.frame_index;

  if (!in.gray.empty()) background_.add(background_level(in.gray));
  // The contrast a kernel must have, once the start's kernels and background are known.
  const double min_contrast = brightness_.has_reference() && background_.has_reference()
                                  ? p.min_kernel_contrast_share * (brightness_.reference() - background_.reference())
                                  : -1.0;
  FeedCounts counts;
  std::vector<cv::Point2d> centroids;
  centroids.reserve(in.objects.size());
  int edge_kernels = 0;
  for (const HealthObject& o : in.objects) {
    if (in.gray.empty()) break;
    const double brightness = kernel_brightness(in.gray, o.bbox, o.area_px);
    const bool bright = min_contrast < 0.0 || brightness - background_.value() >= min_contrast;
    // Static objects: anything as bright as a kernel (dirt lit by the strobe
    // is), once that is known; the dim junk of a segmenter in a dark corner is not.
    // Not touching objects or clumps (at a dense feed kernels merge into them),
    // nor edge objects: at a dense feed the segmenter finds bright objects
    // cut by the border in the same dark corner frame after frame (measured:
    // x = 9, y = 230 px of a 320 x 240 frame at 34 % coverage).
    if (min_contrast >= 0.0 && bright && o.status != ObjectStatus::touching && o.status != ObjectStatus::clump &&
        o.status != ObjectStatus::edge)
      centroids.push_back(o.centroid_px);
    // Kernels of the flow: singles, touching, clumps. Not edge objects: the
    // segmenter's junk on an empty frame lies along the border too.
    if (o.status == ObjectStatus::dust || o.status == ObjectStatus::edge || !bright) continue;
    counts.kernels++;
    if (o.status == ObjectStatus::touching || o.status == ObjectStatus::clump) counts.touching++;
    if (o.status != ObjectStatus::single) continue;
    counts.singles++;
    brightness_.add(brightness);
    if (edge_kernels < p.max_edge_kernels_per_frame && !o.contour.empty()) {
      edge_.add(edge_width_px(in.gray, o.contour, p.edge_width));
      ++edge_kernels;
    }
  }
  feed_.update(counts);
  static_objects_.update(in.gray.empty() ? cv::Size(0, 0) : in.gray.size(), centroids);
  gaps_.update(in.counter, in.pts_ns, in.duration_ns);

  h.background_level = background_.value();
  h.background_reference = background_.reference();
  h.background_drift = background_.drift();
  h.kernel_brightness = brightness_.value();
  h.kernel_brightness_reference = brightness_.reference();
  h.kernel_brightness_ratio = brightness_.ratio();
  h.edge_width_px = edge_.value();
  h.edge_width_reference_px = edge_.reference();
  h.edge_width_ratio = edge_.ratio();
  h.kernels_per_frame = feed_.kernels_per_frame();
  h.touching_share = feed_.touching_share();
  h.frames_without_kernels = feed_.frames_without_kernels();
  h.dropped_frames = gaps_.dropped_total();
  h.dropped_frames_recent = gaps_.dropped_recent();
  h.glass_dirt = static_objects_.static_positions();

  if (std::isfinite(h.kernel_brightness_ratio) && std::abs(h.kernel_brightness_ratio - 1.0) > p.max_light_drift)
    h.warnings.push_back({"light_drift", format("Kernels are %.0f %% as bright as when the line started: check the "
                                                "strobe (its output, power and timing) and the camera's exposure "
                                                "and gain",
                                                100.0 * h.kernel_brightness_ratio)});
  if (std::isfinite(h.edge_width_ratio) && h.edge_width_ratio > p.max_edge_width_ratio)
    h.warnings.push_back({"focus_drift", format("Kernel edges are %.2f px wide against %.2f px when the line "
                                                "started: the lens has lost focus (or the glass is misted), so "
                                                "lengths are misread; refocus",
                                                h.edge_width_px, h.edge_width_reference_px)});
  if (!h.glass_dirt.empty())
    h.warnings.push_back({"glass_dirt", format("%.0f object(s) stay at the same place frame after frame (the first "
                                               "at x = %.0f, y = %.0f px): clean the glass",
                                               static_cast<double>(h.glass_dirt.size()), h.glass_dirt[0].x,
                                               h.glass_dirt[0].y)});
  // A stopped feed is no_kernels, not a dense one whose smoothed counts are still falling.
  if (feed_.frames() >= p.min_feed_frames && feed_.whole_per_frame() >= p.min_whole_per_frame &&
      h.frames_without_kernels < p.no_kernels_frames &&
      std::isfinite(h.touching_share) &&
      h.touching_share > p.max_touching_share)
    h.warnings.push_back({"feed_dense", format("%.0f %% of the kernels touch another (%.1f kernels per frame): the "
                                               "feed is too dense to find single kernels; reduce it",
                                               100.0 * h.touching_share, h.kernels_per_frame)});
  if (h.frames_without_kernels >= p.no_kernels_frames)
    h.warnings.push_back({"no_kernels", format("No kernel in the last %.0f frames: the feed has stopped (or the "
                                               "light is off)",
                                               static_cast<double>(h.frames_without_kernels))});
  if (h.dropped_frames_recent > p.max_dropped_frames)
    h.warnings.push_back({"frame_drops", format("The camera lost %.0f frame(s) in the last %.0f: check the link "
                                                "(packet size, bandwidth) and the host's load",
                                                static_cast<double>(h.dropped_frames_recent),
                                                static_cast<double>(p.gaps.window_frames))});
  hold(h.warnings, h.frame);
  return h;
}

void RigHealth::hold(std::vector<BatchWarning>& warnings, uint64_t frame) {
  // Each code seen now is (re)stamped; one seen within hold_frames stays on
  // with its last sentence, so a measure hovering at its threshold starts
  // and ends its condition once, not every few frames.
  for (const BatchWarning& w : warnings) {
    auto it = std::find_if(held_.begin(), held_.end(), [&](const Held& x) { return x.warning.code == w.code; });
    if (it == held_.end())
      held_.push_back({w, frame});
    else
      *it = {w, frame};
  }
  held_.erase(std::remove_if(held_.begin(), held_.end(),
                             [&](const Held& x) { return frame >= x.last_frame + params_.hold_frames; }),
              held_.end());
  std::vector<BatchWarning> on;
  for (const char* code : kCodeOrder)
    for (const Held& x : held_)
      if (x.warning.code == code) on.push_back(x.warning);
  warnings = on;
}

}  // namespace rice
