// Labelled visibility samples from the simulator's truth, for fitting p(v|l)
// (thesis eq. 4.11): every kernel whose centroid lies in the frame (the flow,
// whatever it touches), visible when the simulator drew it single and whole
// in view. Shared by rice-visibility and rice-eval batches.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/chute_sim.h"
#include "stats/visibility_model.h"

namespace rice_cli {

inline bool centroid_in_frame(const rice::sim::KernelTruth& k, const rice::sim::SimParams& p) {
  return k.centroid_px.x >= 0 && k.centroid_px.y >= 0 && k.centroid_px.x < p.width && k.centroid_px.y < p.height;
}

inline std::vector<rice::VisibilitySample> visibility_samples_from_simulator(const rice::sim::SimParams& p,
                                                                             uint64_t seed, long long frames) {
  rice::sim::ChuteSimulator sim(p, seed);
  std::vector<rice::VisibilitySample> samples;
  for (long long f = 0; f < frames; ++f)
    for (const auto& k : sim.next_frame().kernels)
      if (centroid_in_frame(k, p)) samples.push_back({k.length_mm, k.status == rice::sim::TruthStatus::single});
  return samples;
}

}  // namespace rice_cli
