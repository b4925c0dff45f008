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

std::vector<SceneSingle> SceneSinglesCollector::collect(const SimFrame& frame) {
  cv::Mat binary;
  segment_smooth_hybrid_hist(frame.image, SmoothHybridHistParams{}, binary);
  // ricesegment's default mm² limits at this scale.
  const PostFilterParams filters =
      post_filter_params_in_px(PostFilterAreasMm2{}, 1.0 / (pixels_per_mm_ * pixels_per_mm_));
  const LwcParams lwc = limits_.lwc_params(LwcParams{});  // learned from the earlier frames
  KernelMeasureParams measure;
  measure.pixels_per_mm = pixels_per_mm_;
  std::vector<SceneSingle> out;
  for (const SegmentedObject& o : extract_objects(binary, filters)) {
    if (o.flag != SegmentFlag::kept) continue;
    const LwcResult single = detect_single(o.contour, lwc, pixels_per_mm_);
    if (single.corner_count == 0) limits_.add(single.length_mm, single.width_mm);
    if (!single.single) continue;
    int inside = 0;
    const KernelTruth* truth = nullptr;
    for (const KernelTruth& k : frame.kernels) {
      const cv::Point2f c(static_cast<float>(k.centroid_px.x), static_cast<float>(k.centroid_px.y));
      if (!o.bbox.contains(cv::Point(static_cast<int>(c.x), static_cast<int>(c.y)))) continue;
      if (cv::pointPolygonTest(o.contour, c, false) < 0) continue;
      ++inside;
      truth = &k;
    }
    if (inside != 1 || truth->status != TruthStatus::single) {
      ++left_out_;
      continue;
    }
    const KernelMeasure m = measure_kernel(frame.image, o.contour, o.area_px, measure);
    SceneSingle s;
    s.length_mm = m.length_mm;
    s.width_mm = m.width_mm;
    s.contour_mm = contour_in_mm(o.contour, pixels_per_mm_);
    s.truth_broken = truth->broken;
    s.variety = truth->variety;
    s.truth_length_mm = truth->length_mm;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rice::sim
