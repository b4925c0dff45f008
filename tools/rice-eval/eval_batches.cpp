// rice-eval batches: the batch statistics of thesis §4.1, §4.4 and §4.5 on
// simulated flows against the simulator's truth: by-count broken % without and
// with the visibility-bias corrections, by-mass broken %, and how often each
// batch's 95 % interval covers the flow's true broken share.
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../common/cli.h"
#include "../common/sim_visibility.h"
#include "classify/length_rule.h"
#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "sim/chute_sim.h"
#include "singles/lwc.h"
#include "stats/batch_stats.h"
#include "stats/mass_model.h"
#include "stats/visibility_model.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
  return out;
}

struct Summary {
  int batches = 0;
  double err_uncorrected = 0, err_bayes = 0, err_ml = 0;        // mean (measured - population truth), points
  double abs_uncorrected = 0, abs_bayes = 0, abs_ml = 0;        // mean |error|
  double truth_population = 0, uncorrected = 0, bayes = 0, ml = 0, truth_singles = 0;
  double mass_err_singles = 0, mass_abs_singles = 0;            // by-mass vs truth over the same singles
  double mass_err_population = 0;                               // bayes-corrected by-mass vs population by-mass
  int covers_uncorrected = 0, covers_bayes = 0, covers_ml = 0;  // interval covers the flow's share
  double singles = 0, half_width = 0;
};

void add(Summary& s, const rice::BatchReport& none, const rice::BatchReport& bayes, const rice::BatchReport& ml,
         double flow_pct) {
  const double truth = none.truth_population_broken_pct_count;
  s.batches++;
  s.truth_population += truth;
  s.truth_singles += none.truth_broken_pct_count;
  s.uncorrected += none.broken_pct_count;
  s.bayes += bayes.by_count_corrected.pct;
  s.ml += ml.by_count_corrected.pct;
  s.err_uncorrected += none.broken_pct_count - truth;
  s.err_bayes += bayes.by_count_corrected.pct - truth;
  s.err_ml += ml.by_count_corrected.pct - truth;
  s.abs_uncorrected += std::abs(none.broken_pct_count - truth);
  s.abs_bayes += std::abs(bayes.by_count_corrected.pct - truth);
  s.abs_ml += std::abs(ml.by_count_corrected.pct - truth);
  s.mass_err_singles += none.by_mass.pct - none.truth_broken_pct_mass;
  s.mass_abs_singles += std::abs(none.by_mass.pct - none.truth_broken_pct_mass);
  s.mass_err_population += bayes.by_mass_corrected.pct - none.truth_population_broken_pct_mass;
  s.covers_uncorrected += std::abs(none.broken_pct_count - flow_pct) <= none.interval.half_width;
  s.covers_bayes += std::abs(bayes.by_count_corrected.pct - flow_pct) <= bayes.by_count_corrected.half_width;
  s.covers_ml += std::abs(ml.by_count_corrected.pct - flow_pct) <= ml.by_count_corrected.half_width;
  s.singles += static_cast<double>(none.measured);
  s.half_width += none.interval.half_width;
}

}  // namespace

int run_batches(int argc, char** argv) {
  std::string broken_list = "0.10,0.20", seed_list = "1,2", mass_model = "by-class", shape = "binned";
  double coverage = 0.10, train_seed = 1000, mass_scatter = 0.08;
  long long batch_grains = 25000, batches = 2, train_frames = 600;
  rice_cli::Options cli("rice-eval batches [OPTION...]",
                        "Simulates flows, measures them with the library chain (SMOOTHHYBRIDHIST, post filters,\n"
                        "LWC, PARALLELPRINCIPALAXIS, length rule), and compares each batch with the simulator's\n"
                        "truth: the flow (kernels whose centroid is in the frame) by count, and by mass with\n"
                        "true masses drawn about Table 4.10's class lines. p(v|l) for the Bayes correction is\n"
                        "fitted first on a separate training run at the same coverage (rice-visibility does the\n"
                        "same). Prints one table per broken share.");
  cli.real("coverage", "V", &coverage, "share of the frame covered by kernels (thesis: 0.042, 0.10)")
      .text("broken", "LIST", &broken_list, "broken shares by count, comma-separated")
      .text("seeds", "LIST", &seed_list, "simulator seeds, comma-separated")
      .integer("batch-grains", "N", &batch_grains, "kernels per batch")
      .integer("batches", "N", &batches, "batches per seed and broken share")
      .integer("train-frames", "N", &train_frames, "frames of the p(v|l) training run")
      .real("train-seed", "S", &train_seed, "seed of the training run")
      .real("mass-scatter", "V", &mass_scatter, "relative scatter of true masses about the mass lines")
      .text("visibility-shape", "linear|binned", &shape, "shape of the fitted p(v|l) (see rice-visibility --shape)")
      .text("mass-model", "both|by-class", &mass_model,
            "lines the measurement uses (true masses follow the by-class lines of Table 4.10)");
  bool stop = false;
  if (int rc = cli.parse(argc, argv, 1, nullptr, &stop); rc || stop) return rc;
  std::vector<double> shares, seeds;
  try {
    shares = parse_list(broken_list);
    seeds = parse_list(seed_list);
  } catch (const std::exception&) {
    return cli.error("--broken and --seeds take comma-separated numbers");
  }
  if (batch_grains < 1 || batches < 1 || train_frames < 1) return cli.error("counts must be >= 1");

  try {
    std::printf("rice-eval batches: coverage %.3f, %lld kernels per batch, %lld batches per seed, seeds %s, "
                "mass model %s, p(v|l) %s\n",
                coverage, batch_grains, batches, seed_list.c_str(), mass_model.c_str(), shape.c_str());
    for (double share : shares) {
      rice::sim::SimParams p;
      p.coverage = coverage;
      p.broken_fraction = share;
      rice::sim::validate(p);
      // p(v|l) from a training run's truth.
      const std::vector<rice::VisibilitySample> training =
          rice_cli::visibility_samples_from_simulator(p, static_cast<uint64_t>(train_seed), train_frames);
      const rice::VisibilityModel visibility = rice::fit_visibility_model(
          training, 0.25, 20, shape == "binned" ? rice::VisibilityShape::binned : rice::VisibilityShape::linear);

      rice::BatchParams bp;
      bp.batch_grains = static_cast<uint64_t>(batch_grains);
      bp.mass_model.kind = rice::parse_mass_model_kind(mass_model);
      bp.rolling_batches = 0;
      rice::BatchParams bayes_p = bp, ml_p = bp;
      bayes_p.bias_correction = rice::BiasCorrection::bayes;
      bayes_p.visibility = visibility;
      ml_p.bias_correction = rice::BiasCorrection::miles_lantuejoul;
      rice::MassModel truth_mass;
      truth_mass.kind = rice::MassModelKind::by_class;
      const rice::LengthRuleParams rule;
      Summary summary;
      for (double seed : seeds) {
        rice::sim::ChuteSimulator sim(p, static_cast<uint64_t>(seed));
        std::mt19937_64 mass_rng(static_cast<uint64_t>(seed) ^ 0x6d617373ULL);
        rice::BatchAccumulator none(bp), bayes(bayes_p), ml(ml_p);
        cv::Mat binary;
        for (long long done = 0; done < batches;) {
          const rice::sim::SimFrame frame = sim.next_frame();
          rice::FrameTruthCounts truth;
          for (const auto& k : frame.kernels) {
            const double mass = rice::simulated_kernel_mass_mg(
                k.area_mm2, k.broken ? rice::GrainClass::broken : rice::GrainClass::head, truth_mass, mass_scatter,
                mass_rng);
            if (k.status == rice::sim::TruthStatus::single) {
              truth.singles++;
              truth.singles_mass_mg += mass;
              if (k.broken) truth.broken++, truth.broken_mass_mg += mass;
            }
            if (rice_cli::centroid_in_frame(k, p)) {
              truth.population++;
              truth.population_mass_mg += mass;
              if (k.broken) truth.population_broken++, truth.population_broken_mass_mg += mass;
            }
          }
          for (rice::BatchAccumulator* acc : {&none, &bayes, &ml}) {
            acc->begin_frame(-1, p.width, p.height);
            acc->add_truth(truth);
          }
          rice::segment_smooth_hybrid_hist(frame.image, rice::SmoothHybridHistParams{}, binary);
          for (const auto& o : rice::extract_objects(binary, rice::PostFilterParams{})) {
            if (o.flag != rice::SegmentFlag::kept || !rice::detect_single(o.contour, rice::LwcParams{}).single) continue;
            const rice::KernelMeasure m = rice::measure_kernel(o.contour, o.area_px, rice::KernelMeasureParams{});
            rice::GrainSample g;
            g.length_mm = m.length_mm;
            g.area_mm2 = m.area_mm2;
            g.grain_class = rice::classify_by_length(m.length_mm, rule);
            g.bbox_width_px = o.bbox.width;
            g.bbox_height_px = o.bbox.height;
            for (rice::BatchAccumulator* acc : {&none, &bayes, &ml}) acc->add_grain(g);
          }
          if (none.full()) {
            add(summary, none.close_batch(false), bayes.close_batch(false), ml.close_batch(false), 100.0 * share);
            ++done;
          }
        }
      }
      const double n = summary.batches;
      std::printf("\nbroken %.0f %% by count in the flow; p(v|l) = %.4f %+.4f l (fitted on %zu kernels)\n",
                  100 * share, visibility.intercept, visibility.slope, visibility.kernels);
      std::printf("  batches %d, mean singles per batch %.0f, mean 95 %% half-width %.2f points\n", summary.batches,
                  summary.singles / n, summary.half_width / n);
      std::printf("  %-32s %10s %10s %10s %14s\n", "by count", "mean %", "mean err", "mean |err|", "covers flow");
      std::printf("  %-32s %10.2f %10s %10s %14s\n", "population truth (flow)", summary.truth_population / n, "", "",
                  "");
      std::printf("  %-32s %10.2f %+10.2f %10s %14s\n", "truth over the simulator's singles", summary.truth_singles / n,
                  (summary.truth_singles - summary.truth_population) / n, "", "");
      std::printf("  %-32s %10.2f %+10.2f %10.2f %13.0f%%\n", "uncorrected", summary.uncorrected / n,
                  summary.err_uncorrected / n, summary.abs_uncorrected / n, 100.0 * summary.covers_uncorrected / n);
      std::printf("  %-32s %10.2f %+10.2f %10.2f %13.0f%%\n", "bayes (eq. 4.6-4.10)", summary.bayes / n,
                  summary.err_bayes / n, summary.abs_bayes / n, 100.0 * summary.covers_bayes / n);
      std::printf("  %-32s %10.2f %+10.2f %10.2f %13.0f%%\n", "miles-lantuejoul (eq. 2.23)", summary.ml / n,
                  summary.err_ml / n, summary.abs_ml / n, 100.0 * summary.covers_ml / n);
      std::printf("  by mass: measured - truth over the same singles: mean %+.2f, mean |err| %.2f points;\n"
                  "           bayes-corrected - flow by-mass truth: mean %+.2f points\n",
                  summary.mass_err_singles / n, summary.mass_abs_singles / n, summary.mass_err_population / n);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval batches: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
