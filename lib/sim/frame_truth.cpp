#include "frame_truth.h"

#include <stdexcept>

#include "../stats/mass_model.h"

namespace rice::sim {

std::vector<double> draw_true_masses_mg(const SimFrame& frame, double mass_scatter, std::mt19937_64& rng) {
  MassModel truth_model;
  truth_model.kind = MassModelKind::by_class;
  std::vector<double> masses;
  masses.reserve(frame.kernels.size());
  for (const KernelTruth& k : frame.kernels) {
    masses.push_back(simulated_kernel_mass_mg(k.area_mm2, k.broken ? GrainClass::broken : GrainClass::head,
                                              truth_model, mass_scatter, rng));
  }
  return masses;
}

FrameTruth count_frame_truth(const SimFrame& frame, const std::vector<double>& masses_mg,
                             const std::vector<std::string>* varieties) {
  if (masses_mg.size() != frame.kernels.size()) {
    throw std::invalid_argument("count_frame_truth: " + std::to_string(masses_mg.size()) + " masses for " +
                                std::to_string(frame.kernels.size()) + " kernels");
  }
  FrameTruth truth;
  FrameTruthCounts& c = truth.counts;
  truth.kernels.reserve(frame.kernels.size());
  for (size_t i = 0; i < frame.kernels.size(); ++i) {
    const KernelTruth& k = frame.kernels[i];
    const double mass = masses_mg[i];
    if (k.status == TruthStatus::single) {
      c.singles++;
      c.singles_mass_mg += mass;
      if (k.broken) {
        c.broken++;
        c.broken_mass_mg += mass;
      }
    }
    if (k.centroid_px.x >= 0 && k.centroid_px.y >= 0 && k.centroid_px.x < frame.image.cols &&
        k.centroid_px.y < frame.image.rows) {
      c.population++;
      c.population_mass_mg += mass;
      if (k.broken) {
        c.population_broken++;
        c.population_broken_mass_mg += mass;
      }
    }
    KernelTruthRecord record;
    record.kernel = k;
    record.mass_mg = mass;
    if (varieties && k.variety >= 0 && k.variety < static_cast<int>(varieties->size()))
      record.variety = (*varieties)[static_cast<size_t>(k.variety)];
    truth.kernels.push_back(std::move(record));
  }
  return truth;
}

}  // namespace rice::sim
