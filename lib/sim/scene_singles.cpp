#include "scene_singles.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "../length/kernel_measure.h"
#include "../segment/post_filters.h"
#include "../segment/smooth_hybrid_hist.h"
#include "../shape/signature_start.h"
#include "../singles/lwc.h"

namespace rice::sim {

SceneSinglesCollector::SceneSinglesCollector(double pixels_per_mm) : pixels_per_mm_(pixels_per_mm) {
  if (!(pixels_per_mm > 0.0)) throw std::invalid_argument("SceneSinglesCollector: pixels_per_mm must be positive");
}

std::vector<DetectedSingle> SceneSinglesCollector::detect(const SimFrame& frame) {
  cv::Mat binary;
  segment_smooth_hybrid_hist(frame.image, SmoothHybridHistParams{}, binary);
  // ricesegment's default mm² limits at this scale.
  const PostFilterParams filters =
      post_filter_params_in_px(PostFilterAreasMm2{}, 1.0 / (pixels_per_mm_ * pixels_per_mm_));
  const LwcParams lwc = limits_.lwc_params(LwcParams{});  // learned from the earlier frames
  KernelMeasureParams measure;
  measure.pixels_per_mm = pixels_per_mm_;
  std::vector<DetectedSingle> out;
  for (SegmentedObject& o : extract_objects(binary, filters)) {
    if (o.flag != SegmentFlag::kept) continue;
    const LwcResult single = detect_single(o.contour, lwc, pixels_per_mm_);
    if (single.corner_count == 0) limits_.add(single.length_mm, single.width_mm);
    if (!single.single) continue;
    int inside = 0, truth = -1;
    for (size_t i = 0; i < frame.kernels.size(); ++i) {
      const cv::Point2d& centroid = frame.kernels[i].centroid_px;
      const cv::Point2f c(static_cast<float>(centroid.x), static_cast<float>(centroid.y));
      if (!o.bbox.contains(cv::Point(static_cast<int>(c.x), static_cast<int>(c.y)))) continue;
      if (cv::pointPolygonTest(o.contour, c, false) < 0) continue;
      ++inside;
      truth = static_cast<int>(i);
    }
    const KernelMeasure m = measure_kernel(frame.image, o.contour, o.area_px, measure);
    DetectedSingle d;
    d.centroid_px = o.centroid_px;
    d.length_mm = m.length_mm;
    d.width_mm = m.width_mm;
    d.truth = inside == 1 ? truth : -1;
    d.contour = std::move(o.contour);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<SceneSingle> SceneSinglesCollector::collect(const SimFrame& frame) {
  std::vector<SceneSingle> out;
  for (const DetectedSingle& d : detect(frame)) {
    const KernelTruth* truth = d.truth >= 0 ? &frame.kernels[static_cast<size_t>(d.truth)] : nullptr;
    if (!truth || truth->status != TruthStatus::single) {
      ++left_out_;
      continue;
    }
    SceneSingle s;
    s.length_mm = d.length_mm;
    s.width_mm = d.width_mm;
    s.contour_mm = contour_in_mm(d.contour, pixels_per_mm_);
    s.truth_broken = truth->broken;
    s.variety = truth->variety;
    s.truth_length_mm = truth->length_mm;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rice::sim
