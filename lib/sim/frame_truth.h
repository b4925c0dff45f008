// The simulator's ground truth of one frame, as the chain's checkers use it:
// the singles (single and wholly in view: what the chain should measure),
// the population (centroid inside the frame: an unbiased sample of the flow
// whatever the kernels touch), and every kernel in view with its true mass.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "chute_sim.h"

namespace rice::sim {

struct FrameTruthCounts {
  uint64_t singles = 0;
  uint64_t broken = 0;
  double singles_mass_mg = 0.0;
  double broken_mass_mg = 0.0;
  uint64_t population = 0;
  uint64_t population_broken = 0;
  double population_mass_mg = 0.0;
  double population_broken_mass_mg = 0.0;
};

// One kernel of the frame's truth (KernelTruth plus what the chain compares).
struct KernelTruthRecord {
  KernelTruth kernel;
  double mass_mg = 0.0;
  std::string variety;  // real-kernel scene: the photo's variety; empty otherwise
};

struct FrameTruth {
  FrameTruthCounts counts;
  std::vector<KernelTruthRecord> kernels;
};

// True masses of the frame's kernels, drawn from the class lines of Table
// 4.10 (by class) with relative scatter mass_scatter: so that the chain's
// default single line is, as in a mill, a model and not the truth.
std::vector<double> draw_true_masses_mg(const SimFrame& frame, double mass_scatter, std::mt19937_64& rng);

// Counts the frame's truth; masses_mg has one entry per frame.kernels,
// varieties names the real-kernel scene's variety indices (or is null).
// Throws std::invalid_argument when masses_mg has the wrong size.
FrameTruth count_frame_truth(const SimFrame& frame, const std::vector<double>& masses_mg,
                             const std::vector<std::string>* varieties = nullptr);

}  // namespace rice::sim
