// Labelled visibility samples from the simulator, for fitting p(v|l) (thesis
// eq. 4.11), and the library chain that measures simulated frames. Shared by
// rice-visibility and rice-eval batches.
//
// The flow is every kernel whose centroid lies in the frame, whatever it
// touches. A kernel is "visible" either when the simulator drew it single and
// whole in view (labels = truth), or when the library chain measured it as a
// single kernel (labels = chain: what the batch statistics really see; the
// chain's singles are matched to the simulator's kernels by centroid, and a
// visible kernel carries the length the chain measured, the length the Bayes
// correction is applied to). docs/statistics.md measures the difference.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/length_rule.h"
#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "sim/chute_sim.h"
#include "singles/lwc.h"
#include "stats/visibility_model.h"

namespace rice_cli {

inline bool centroid_in_frame(const rice::sim::KernelTruth& k, const rice::sim::SimParams& p) {
  return k.centroid_px.x >= 0 && k.centroid_px.y >= 0 && k.centroid_px.x < p.width && k.centroid_px.y < p.height;
}

// One kernel the library chain measured as single.
struct ChainSingle {
  double length_mm = 0.0;
  double area_mm2 = 0.0;
  int bbox_width_px = 0, bbox_height_px = 0;
  cv::Point2d centroid_px;
  rice::GrainClass grain_class = rice::GrainClass::unknown;
};

// The library chain of rice-eval batches: SMOOTHHYBRIDHIST, post filters, LWC,
// default length (ROTATINGCALIPERS, sub-pixel boundary, as ricelength), length rule at its default tau.
inline std::vector<ChainSingle> measure_chain_singles(const cv::Mat& image, cv::Mat& binary) {
  std::vector<ChainSingle> out;
  const rice::LengthRuleParams rule;
  rice::segment_smooth_hybrid_hist(image, rice::SmoothHybridHistParams{}, binary);
  for (const auto& o : rice::extract_objects(binary, rice::PostFilterParams{})) {
    if (o.flag != rice::SegmentFlag::kept || !rice::detect_single(o.contour, rice::LwcParams{}, rice::kDefaultPixelsPerMm).single) continue;
    const rice::KernelMeasure m = rice::measure_kernel(image, o.contour, o.area_px, rice::KernelMeasureParams{});
    ChainSingle s;
    s.length_mm = m.length_mm;
    s.area_mm2 = m.area_mm2;
    s.bbox_width_px = o.bbox.width;
    s.bbox_height_px = o.bbox.height;
    s.centroid_px = o.centroid_px;
    s.grain_class = rice::classify_by_length(m.length_mm, rule);
    out.push_back(s);
  }
  return out;
}

// For each chain single, the index of the simulator kernel whose centroid is
// nearest and within max_px (a touching pair measured as one has its centroid
// between the two and matches neither), or -1.
inline std::vector<int> match_to_truth(const std::vector<ChainSingle>& singles,
                                       const std::vector<rice::sim::KernelTruth>& kernels, double max_px = 3.0) {
  std::vector<int> match(singles.size(), -1);
  for (size_t i = 0; i < singles.size(); ++i) {
    double best = max_px * max_px;
    for (size_t k = 0; k < kernels.size(); ++k) {
      const double dx = singles[i].centroid_px.x - kernels[k].centroid_px.x;
      const double dy = singles[i].centroid_px.y - kernels[k].centroid_px.y;
      if (dx * dx + dy * dy <= best) best = dx * dx + dy * dy, match[i] = static_cast<int>(k);
    }
  }
  return match;
}

enum class VisibilityLabels { truth, chain };

inline VisibilityLabels parse_visibility_labels(const std::string& name) {
  if (name == "truth") return VisibilityLabels::truth;
  if (name == "chain") return VisibilityLabels::chain;
  throw std::invalid_argument("visibility labels must be truth or chain, not '" + name + "'");
}

// Samples of one simulated frame from the chain's singles (and their matches,
// match_to_truth): every kernel of the flow, visible when the chain measured
// it as single, with the chain's length then and the true length otherwise. A
// chain single that matches no kernel of the flow (e.g. two touching kernels
// taken for one) is a visible sample of its own: the batch weights it like any
// other.
// (keep_unmatched = false leaves those out: rice-eval batches --diagnose uses
// it to measure what they do to the correction.)
inline void append_chain_visibility_samples(const rice::sim::SimFrame& frame, const rice::sim::SimParams& p,
                                            const std::vector<ChainSingle>& singles, const std::vector<int>& match,
                                            std::vector<rice::VisibilitySample>& samples, bool keep_unmatched = true) {
  const auto group = static_cast<int64_t>(frame.index);  // a frame's kernels are one draw (VisibilitySample)
  std::vector<int> measured_as(frame.kernels.size(), -1);
  for (size_t i = 0; i < singles.size(); ++i) {
    const int k = match[i];
    const bool in_flow = k >= 0 && centroid_in_frame(frame.kernels[static_cast<size_t>(k)], p);
    if (in_flow && measured_as[static_cast<size_t>(k)] < 0)
      measured_as[static_cast<size_t>(k)] = static_cast<int>(i);
    else if (keep_unmatched)
      samples.push_back({singles[i].length_mm, true, group});
  }
  for (size_t k = 0; k < frame.kernels.size(); ++k) {
    if (!centroid_in_frame(frame.kernels[k], p)) continue;
    if (measured_as[k] >= 0)
      samples.push_back({singles[static_cast<size_t>(measured_as[k])].length_mm, true, group});
    else
      samples.push_back({frame.kernels[k].length_mm, false, group});
  }
}

// Samples of one frame labelled by the simulator: every kernel of the flow,
// visible when it was drawn single, at its true length.
inline void append_truth_visibility_samples(const rice::sim::SimFrame& frame, const rice::sim::SimParams& p,
                                            std::vector<rice::VisibilitySample>& samples) {
  for (const auto& k : frame.kernels)
    if (centroid_in_frame(k, p))
      samples.push_back({k.length_mm, k.status == rice::sim::TruthStatus::single, static_cast<int64_t>(frame.index)});
}

// Samples of one simulated frame, labelled by the simulator or by the chain.
inline void append_visibility_samples(const rice::sim::SimFrame& frame, const rice::sim::SimParams& p,
                                      VisibilityLabels labels, cv::Mat& binary,
                                      std::vector<rice::VisibilitySample>& samples) {
  if (labels == VisibilityLabels::truth) {
    append_truth_visibility_samples(frame, p, samples);
    return;
  }
  const std::vector<ChainSingle> singles = measure_chain_singles(frame.image, binary);
  append_chain_visibility_samples(frame, p, singles, match_to_truth(singles, frame.kernels), samples);
}

inline std::vector<rice::VisibilitySample> visibility_samples_from_simulator(
    const rice::sim::SimParams& p, uint64_t seed, long long frames, VisibilityLabels labels = VisibilityLabels::truth) {
  rice::sim::ChuteSimulator sim(p, seed);
  std::vector<rice::VisibilitySample> samples;
  cv::Mat binary;
  for (long long f = 0; f < frames; ++f) append_visibility_samples(sim.next_frame(), p, labels, binary, samples);
  return samples;
}

}  // namespace rice_cli
