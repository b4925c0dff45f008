// The measuring chain in the library, as the elements run it with their
// defaults (ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles !
// ricelength ! riceclassify ! ricebatch): SMOOTHHYBRIDHIST and the post
// filters with the default areas at the frame's scale, LWC with the limits
// learned from the flow, the sub-pixel Feret length through the calibration,
// the length rule (head length 6.6 mm), the batch accumulator. Shared by
// bench_chain (BM_Chain) and bench_elements (the elements' overhead).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "calib/calibration.h"
#include "classify/length_rule.h"
#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/segmenter.h"
#include "singles/lwc.h"
#include "singles/singles_limits.h"
#include "stats/batch_stats.h"

namespace rice_bench {

class LibraryChain {
 public:
  explicit LibraryChain(double pixels_per_mm = 12.0)
      : calibration_(rice::Calibration::uniform(pixels_per_mm)), batch_(rice::BatchParams{}) {}

  // One frame through the chain; returns the number of single kernels measured.
  int process(const cv::Mat& gray, int64_t pts_ns) {
    const cv::Point2d centre((gray.cols - 1) / 2.0, (gray.rows - 1) / 2.0);
    rice::segment_frame(gray, segment_params_, binary_.frame(gray.size()));
    const auto objects = rice::extract_objects(
        binary_, rice::post_filter_params_in_px(rice::PostFilterAreasMm2{}, calibration_.pixel_area_mm2(centre)));
    const rice::LwcParams lwc = limits_.lwc_params(fixed_limits_);
    batch_.begin_frame(pts_ns, gray.cols, gray.rows);
    int singles = 0;
    rice::FrameObjectCounts counts;
    for (const auto& o : objects) {
      counts.objects++;
      if (o.flag != rice::SegmentFlag::kept) continue;
      const rice::LwcResult r = rice::detect_single(o.contour, lwc, calibration_.pixels_per_mm_at(o.centroid_px));
      if (r.corner_count == 0) limits_.add(r.length_mm, r.width_mm);
      if (!r.single) continue;
      const rice::KernelMeasure m = rice::measure_kernel(gray, o.contour, o.area_px, measure_params_, calibration_);
      // The grain as ricebatch adds it (its width and area feed the batch's checks).
      rice::GrainSample g;
      g.length_mm = m.length_mm;
      g.width_mm = m.width_mm;
      g.area_mm2 = m.area_mm2;
      g.grain_class = rice::classify_by_length(m.length_mm, rule_);
      g.by_length_rule = true;
      g.bbox_width_px = o.bbox.width;
      g.bbox_height_px = o.bbox.height;
      batch_.add_grain(g);
      counts.singles++;
      ++singles;
    }
    batch_.add_counts(counts);
    if (batch_.full()) batch_.close_batch(false);
    return singles;
  }

  // The end of the stream: the partial batch closed, as ricebatch closes it at
  // end-of-stream (its statistics and checks are library work the elements do too).
  void finish() {
    if (!batch_.empty()) batch_.close_batch(true);
  }

 private:
  rice::Calibration calibration_;
  rice::SegmentParams segment_params_;
  rice::LwcParams fixed_limits_;
  rice::SinglesLimitsEstimator limits_;
  rice::KernelMeasureParams measure_params_;
  rice::LengthRuleParams rule_;
  rice::BatchAccumulator batch_;
  rice::BorderedBinary binary_;  // traced where it lies (as ricesegment does)
};

}  // namespace rice_bench
