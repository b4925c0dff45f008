// Labelled visibility samples from the real-kernel scene (frames composed
// from photographs of single kernels, lib/sim/real_kernel_scene.h), for
// fitting p(v|l) (thesis eq. 4.11) on a mill's own kernels at its own scale:
// rice-visibility --kernels.
//
// As sim_visibility.h does for the synthetic scene: the flow is every kernel
// whose centroid lies in the frame; "visible" is the simulator's single
// (labels = truth) or the chain's (labels = chain: the default chain of the
// elements, ricesingles' limits learned from the flow, SceneSinglesCollector;
// a detected single holding one kernel's centroid makes that kernel visible at
// its measured length, one holding none or several is a visible sample of its own).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/real_kernel_scene.h"
#include "sim/scene_singles.h"
#include "sim_visibility.h"

namespace rice_cli {

inline std::vector<rice::VisibilitySample> visibility_samples_from_real_scene(
    std::shared_ptr<const rice::sim::KernelPhotoSet> photos, const rice::sim::RealSceneParams& params, uint64_t seed,
    long long frames, VisibilityLabels labels) {
  rice::sim::RealKernelScene scene(std::move(photos), params, seed);
  rice::sim::SceneSinglesCollector chain(params.frame.pixels_per_mm);
  std::vector<rice::VisibilitySample> samples;
  for (long long f = 0; f < frames; ++f) {
    const rice::sim::SimFrame frame = scene.next_frame();
    if (labels == VisibilityLabels::truth) {
      append_truth_visibility_samples(frame, params.frame, samples);
      continue;
    }
    std::vector<ChainSingle> singles;
    std::vector<int> match;
    for (const rice::sim::DetectedSingle& d : chain.detect(frame)) {
      ChainSingle s;
      s.length_mm = d.length_mm;
      s.centroid_px = d.centroid_px;
      singles.push_back(s);
      match.push_back(d.truth);
    }
    append_chain_visibility_samples(frame, params.frame, singles, match, samples);
  }
  return samples;
}

}  // namespace rice_cli
