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
#include "sim/batch_truth.h"
#include "sim/frame_truth.h"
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
  double bayes_half_width = 0, bayes_model_half_width = 0, bayes_sampling_half_width = 0;
  int covers_bayes_sampling = 0;  // the corrected figure's sampling-only interval covers the flow
  double bayes_sum2 = 0, bayes_var_stated = 0;  // spread of the corrected figure against its stated variance
};

void add(Summary& s, const rice::BatchReport& none, const rice::BatchReport& bayes, const rice::BatchReport& ml,
         const rice::sim::BatchTruth& batch_truth, double flow_pct) {
  const double truth = batch_truth.population_broken_pct_count;
  s.batches++;
  s.truth_population += truth;
  s.truth_singles += batch_truth.broken_pct_count;
  s.uncorrected += none.broken_pct_count;
  s.bayes += bayes.by_count_corrected.pct;
  s.ml += ml.by_count_corrected.pct;
  s.err_uncorrected += none.broken_pct_count - truth;
  s.err_bayes += bayes.by_count_corrected.pct - truth;
  s.err_ml += ml.by_count_corrected.pct - truth;
  s.abs_uncorrected += std::abs(none.broken_pct_count - truth);
  s.abs_bayes += std::abs(bayes.by_count_corrected.pct - truth);
  s.abs_ml += std::abs(ml.by_count_corrected.pct - truth);
  s.mass_err_singles += none.by_mass.pct - batch_truth.broken_pct_mass;
  s.mass_abs_singles += std::abs(none.by_mass.pct - batch_truth.broken_pct_mass);
  s.mass_err_population += bayes.by_mass_corrected.pct - batch_truth.population_broken_pct_mass;
  s.covers_uncorrected += std::abs(none.broken_pct_count - flow_pct) <= none.interval.half_width;
  s.covers_bayes += std::abs(bayes.by_count_corrected.pct - flow_pct) <= bayes.by_count_corrected.half_width;
  s.covers_ml += std::abs(ml.by_count_corrected.pct - flow_pct) <= ml.by_count_corrected.half_width;
  s.covers_bayes_sampling +=
      std::abs(bayes.by_count_corrected.pct - flow_pct) <= bayes.by_count_corrected.sampling_half_width;
  s.bayes_half_width += bayes.by_count_corrected.half_width;
  s.bayes_sum2 += bayes.by_count_corrected.pct * bayes.by_count_corrected.pct;
  s.bayes_var_stated += std::pow(bayes.by_count_corrected.half_width / 2, 2);
  s.bayes_model_half_width += bayes.by_count_corrected.model_half_width;
  s.bayes_sampling_half_width += bayes.by_count_corrected.sampling_half_width;
  s.singles += static_cast<double>(none.measured);
  s.half_width += none.interval.half_width;
}

// Pooled estimates of the by-count broken share of one long run, every
// estimator on the same kernels, so that their differences are free of
// sampling noise: where the Bayes correction's residual bias comes from.
struct NamedModel {
  std::string name;
  rice::VisibilityModel model;
};

double bayes_pct(const std::vector<std::pair<double, bool>>& grains, const rice::VisibilityModel& m) {
  double sw = 0, swb = 0;
  for (const auto& [length, broken] : grains) {
    const double w = 1.0 / m.p_visible(length);
    sw += w;
    swb += broken ? w : 0.0;
  }
  return sw > 0 ? 100.0 * swb / sw : NAN;
}

void diagnose(const rice::sim::SimParams& p, uint64_t seed, long long frames, std::vector<NamedModel> models,
              rice::VisibilityShape shape) {
  rice::sim::ChuteSimulator sim(p, seed);
  cv::Mat binary;
  std::vector<std::pair<double, bool>> chain, chain_true, sim_singles, chain_matched;  // (length, broken)
  std::vector<rice::VisibilitySample> in_truth, in_chain, in_chain_matched;
  uint64_t population = 0, population_broken = 0, matched_single = 0, matched_touching = 0, matched_edge = 0,
           unmatched = 0, broken_as_head = 0, head_as_broken = 0;
  double length_err = 0, length_err2 = 0;
  for (long long f = 0; f < frames; ++f) {
    const rice::sim::SimFrame frame = sim.next_frame();
    for (const auto& k : frame.kernels) {
      if (rice_cli::centroid_in_frame(k, p)) population++, population_broken += k.broken;
      if (k.status == rice::sim::TruthStatus::single) sim_singles.emplace_back(k.length_mm, k.broken);
    }
    const std::vector<rice_cli::ChainSingle> singles = rice_cli::measure_chain_singles(frame.image, binary);
    const std::vector<int> match = rice_cli::match_to_truth(singles, frame.kernels);
    for (size_t i = 0; i < singles.size(); ++i) {
      const bool broken = singles[i].grain_class == rice::GrainClass::broken;
      chain.emplace_back(singles[i].length_mm, broken);
      if (match[i] < 0) {
        unmatched++;
        chain_true.emplace_back(singles[i].length_mm, broken);
        continue;
      }
      const rice::sim::KernelTruth& k = frame.kernels[static_cast<size_t>(match[i])];
      chain_true.emplace_back(k.length_mm, k.broken);
      if (rice_cli::centroid_in_frame(k, p)) chain_matched.emplace_back(singles[i].length_mm, broken);
      matched_single += k.status == rice::sim::TruthStatus::single;
      matched_touching += k.status == rice::sim::TruthStatus::touching;
      matched_edge += k.status == rice::sim::TruthStatus::edge;
      broken_as_head += k.broken && !broken;
      head_as_broken += !k.broken && broken;
      const double e = singles[i].length_mm - k.length_mm;
      length_err += e, length_err2 += e * e;
    }
    for (const auto& k : frame.kernels)
      if (rice_cli::centroid_in_frame(k, p))
        in_truth.push_back({k.length_mm, k.status == rice::sim::TruthStatus::single});
    rice_cli::append_chain_visibility_samples(frame, p, singles, match, in_chain);
    rice_cli::append_chain_visibility_samples(frame, p, singles, match, in_chain_matched, false);
  }
  models.push_back({"in-sample, truth labels", rice::fit_visibility_model(in_truth, 0.25, 20, shape)});
  models.push_back({"in-sample, chain labels", rice::fit_visibility_model(in_chain, 0.25, 20, shape)});
  const double truth = 100.0 * static_cast<double>(population_broken) / static_cast<double>(population);
  const auto share = [](const std::vector<std::pair<double, bool>>& v) {
    double b = 0;
    for (const auto& g : v) b += g.second;
    return 100.0 * b / static_cast<double>(v.size());
  };
  const double nm = static_cast<double>(chain.size() - unmatched);
  std::printf("\ndiagnosis: seed %llu, %lld frames, flow %llu kernels, %.3f %% broken (asked %.1f %%)\n",
              static_cast<unsigned long long>(seed), frames, static_cast<unsigned long long>(population), truth,
              100 * p.broken_fraction);
  std::printf("  chain singles %zu: matched to a simulator single %llu, touching %llu, edge %llu, unmatched %llu;\n"
              "  broken measured as head %llu, head as broken %llu; measured - true length: mean %+.4f, sd %.4f mm\n",
              chain.size(), static_cast<unsigned long long>(matched_single),
              static_cast<unsigned long long>(matched_touching), static_cast<unsigned long long>(matched_edge),
              static_cast<unsigned long long>(unmatched), static_cast<unsigned long long>(broken_as_head),
              static_cast<unsigned long long>(head_as_broken), length_err / nm,
              std::sqrt(std::max(0.0, length_err2 / nm - (length_err / nm) * (length_err / nm))));
  std::printf("  %-52s %10s %10s\n", "estimate (pooled)", "%", "- flow");
  std::printf("  %-52s %10.3f %+10.3f\n", "uncorrected, simulator singles", share(sim_singles),
              share(sim_singles) - truth);
  std::printf("  %-52s %10.3f %+10.3f\n", "uncorrected, chain singles", share(chain), share(chain) - truth);
  {
    // Without the chain singles that are no kernel of the flow (two touching
    // kernels measured as one, mostly): their share of the correction's bias.
    const rice::VisibilityModel m = rice::fit_visibility_model(in_chain_matched, 0.25, 20, shape);
    const double a = bayes_pct(chain_matched, m);
    std::printf("  %-52s %10.3f %+10.3f\n", "bayes in-sample, chain labels, matched singles only", a, a - truth);
  }
  for (const NamedModel& m : models) {
    const double a = bayes_pct(chain, m.model), b = bayes_pct(chain_true, m.model), c = bayes_pct(sim_singles, m.model);
    std::printf("  %-52s %10.3f %+10.3f\n", ("bayes " + m.name + ": chain").c_str(), a, a - truth);
    std::printf("  %-52s %10.3f %+10.3f\n", ("bayes " + m.name + ": chain, true l").c_str(), b, b - truth);
    std::printf("  %-52s %10.3f %+10.3f\n", ("bayes " + m.name + ": sim singles").c_str(), c, c - truth);
  }
  std::fflush(stdout);
}

// How far apart p(v|l) fits from independent training runs put the corrected
// figure of the same kernels, against the model half-width each fit reports:
// whether the interval's model term is the fit's real error. One pooled test
// run (its sampling error is common to every fit), n_fits training runs.
void model_spread(const rice::sim::SimParams& p, uint64_t seed, long long frames, uint64_t train_seed,
                  long long train_frames, int n_fits, rice_cli::VisibilityLabels labels, rice::VisibilityShape shape) {
  rice::sim::ChuteSimulator sim(p, seed);
  cv::Mat binary;
  std::vector<rice::GrainSample> grains;
  uint64_t population = 0, population_broken = 0;
  for (long long f = 0; f < frames; ++f) {
    const rice::sim::SimFrame frame = sim.next_frame();
    for (const auto& k : frame.kernels)
      if (rice_cli::centroid_in_frame(k, p)) population++, population_broken += k.broken;
    for (const rice_cli::ChainSingle& c : rice_cli::measure_chain_singles(frame.image, binary)) {
      rice::GrainSample g;
      g.length_mm = c.length_mm;
      g.grain_class = c.grain_class;
      grains.push_back(g);
    }
  }
  const double truth = 100.0 * static_cast<double>(population_broken) / static_cast<double>(population);
  std::printf("\nmodel spread: test seed %llu, %lld frames, %zu chain singles, flow %llu kernels %.3f %% broken "
              "(asked %.1f %%); %d fits of %lld frames from seed %llu\n",
              static_cast<unsigned long long>(seed), frames, grains.size(), static_cast<unsigned long long>(population),
              truth, 100 * p.broken_fraction, n_fits, train_frames, static_cast<unsigned long long>(train_seed));
  std::printf("  %6s %10s %10s %14s %14s\n", "fit", "bayes %", "- flow", "model 2 se", "sampling 2 se");
  double sum = 0, sum2 = 0, sum_model_var = 0, sampling_hw = 0;
  for (int i = 0; i < n_fits; ++i) {
    const uint64_t ts = train_seed + static_cast<uint64_t>(i);
    const rice::VisibilityModel m = rice::fit_visibility_model(
        rice_cli::visibility_samples_from_simulator(p, ts, train_frames, labels), 0.25, 20, shape);
    for (rice::GrainSample& g : grains) g.weight = 1.0 / m.p_visible(g.length_mm);
    const rice::RatioEstimate r = rice::broken_share_by_count(grains, true, &m);
    std::printf("  %6llu %10.3f %+10.3f %14.3f %14.3f\n", static_cast<unsigned long long>(ts), r.pct, r.pct - truth,
                r.model_half_width, r.sampling_half_width);
    std::fflush(stdout);
    sum += r.pct, sum2 += r.pct * r.pct;
    sum_model_var += (r.model_half_width / 2) * (r.model_half_width / 2);
    sampling_hw += r.sampling_half_width;
  }
  const double n = n_fits;
  const double mean = sum / n;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : NAN;
  const double stated = std::sqrt(sum_model_var / n);
  std::printf("  mean over fits %.3f (%+.3f vs the flow; the test run's own sampling 2 se %.3f)\n"
              "  sd over fits %.3f points; stated model se (rms) %.3f; ratio observed / stated %.2f\n",
              mean, mean - truth, sampling_hw / n, sd, stated, sd / stated);
  std::fflush(stdout);
}

}  // namespace

int run_batches(int argc, char** argv) {
  std::string broken_list = "0.10,0.20", seed_list = "1,2", mass_model = "by-class", shape = "binned";
  std::string train_labels = "chain";
  long long diagnose_frames = 0, spread_fits = 0;
  bool train_per_seed = false, per_batch = false;
  double coverage = 0.10, train_seed = 1000, mass_scatter = 0.08;
  long long batch_grains = 25000, batches = 2, train_frames = 600;
  rice_cli::Options cli("rice-eval batches [OPTION...]",
                        "Simulates flows, measures them with the library chain (SMOOTHHYBRIDHIST, post filters,\n"
                        "LWC, ricelength's default length, length rule), and compares each batch with the simulator's\n"
                        "truth: the flow (kernels whose centroid is in the frame) by count, and by mass with\n"
                        "true masses drawn about Table 4.10's class lines. p(v|l) for the Bayes correction is\n"
                        "fitted first on a separate training run at the same coverage, by default on the chain's\n"
                        "own singles at their measured lengths (rice-visibility does the same). The corrected\n"
                        "interval carries the fit's uncertainty. Prints one table per broken share.");
  cli.real("coverage", "V", &coverage, "share of the frame covered by kernels (thesis: 0.042, 0.10)")
      .text("broken", "LIST", &broken_list, "broken shares by count, comma-separated")
      .text("seeds", "LIST", &seed_list, "simulator seeds, comma-separated")
      .integer("batch-grains", "N", &batch_grains, "kernels per batch")
      .integer("batches", "N", &batches, "batches per seed and broken share")
      .integer("train-frames", "N", &train_frames, "frames of the p(v|l) training run")
      .real("train-seed", "S", &train_seed, "seed of the training run")
      .real("mass-scatter", "V", &mass_scatter, "relative scatter of true masses about the mass lines")
      .text("train-labels", "truth|chain", &train_labels,
            "visible in the training run: drawn single by the simulator, or measured single by the chain")
      .flag("train-per-seed", &train_per_seed,
            "a training run per simulator seed (seeds train-seed, train-seed + 1, ...), not one for all")
      .flag("per-batch", &per_batch, "also print each batch: truth, corrected figure and its half-widths")
      .integer("diagnose", "FRAMES", &diagnose_frames,
               "instead of batches, pool FRAMES frames of the first seed and compare p(v|l) fits on them")
      .integer("model-spread", "FITS", &spread_fits,
               "instead of batches, fit p(v|l) FITS times (seeds train-seed, +1, ...), apply each to one "
               "pooled run of --diagnose FRAMES (1500) frames: spread against stated model half-width")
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
                "mass model %s, p(v|l) %s, trained on %lld frames of seed %.0f%s, %s labels\n",
                coverage, batch_grains, batches, seed_list.c_str(), mass_model.c_str(), shape.c_str(), train_frames,
                train_seed, train_per_seed ? " (+1 per simulator seed)" : "", train_labels.c_str());
    for (double share : shares) {
      rice::sim::SimParams p;
      p.coverage = coverage;
      p.broken_fraction = share;
      rice::sim::validate(p);
      // p(v|l) from a training run's truth.
      const rice::VisibilityShape vshape =
          shape == "binned" ? rice::VisibilityShape::binned : rice::VisibilityShape::linear;
      const rice_cli::VisibilityLabels labels = rice_cli::parse_visibility_labels(train_labels);
      if (spread_fits > 0) {
        model_spread(p, static_cast<uint64_t>(seeds.at(0)), diagnose_frames > 0 ? diagnose_frames : 1500,
                     static_cast<uint64_t>(train_seed), train_frames, static_cast<int>(spread_fits), labels, vshape);
        continue;
      }
      if (diagnose_frames > 0) {
        std::vector<NamedModel> models;
        for (const auto lab : {rice_cli::VisibilityLabels::truth, rice_cli::VisibilityLabels::chain}) {
          const std::string ln = lab == rice_cli::VisibilityLabels::truth ? "truth" : "chain";
          for (const auto& [ts, tf] : std::vector<std::pair<double, long long>>{
                   {train_seed, train_frames}, {train_seed + 1, train_frames}, {train_seed + 2, train_frames},
                   {train_seed + 3, 4 * train_frames}}) {
            char name[120];
            std::snprintf(name, sizeof name, "%s labels, seed %.0f, %lld frames", ln.c_str(), ts, tf);
            models.push_back({name, rice::fit_visibility_model(rice_cli::visibility_samples_from_simulator(
                                                                   p, static_cast<uint64_t>(ts), tf, lab),
                                                               0.25, 20, vshape)});
          }
        }
        diagnose(p, static_cast<uint64_t>(seeds.at(0)), diagnose_frames, models, vshape);
        continue;
      }
      const auto train = [&](double s) {
        return rice::fit_visibility_model(
            rice_cli::visibility_samples_from_simulator(p, static_cast<uint64_t>(s), train_frames, labels), 0.25, 20,
            vshape);
      };
      rice::VisibilityModel visibility = train(train_seed);

      rice::BatchParams bp;
      bp.batch_grains = static_cast<uint64_t>(batch_grains);
      bp.mass_model.kind = rice::parse_mass_model_kind(mass_model);
      bp.rolling_batches = 0;
      rice::BatchParams bayes_p = bp, ml_p = bp;
      bayes_p.bias_correction = rice::BiasCorrection::bayes;
      bayes_p.visibility = visibility;
      ml_p.bias_correction = rice::BiasCorrection::miles_lantuejoul;
      Summary summary;
      for (size_t si = 0; si < seeds.size(); ++si) {
        const double seed = seeds[si];
        // Each seed's batches get their own training run: the model's error is
        // then drawn afresh per seed, as it is per mill, and coverage counts it.
        if (train_per_seed && si > 0) bayes_p.visibility = visibility = train(train_seed + static_cast<double>(si));
        rice::sim::ChuteSimulator sim(p, static_cast<uint64_t>(seed));
        std::mt19937_64 mass_rng(static_cast<uint64_t>(seed) ^ 0x6d617373ULL);
        rice::BatchAccumulator none(bp), bayes(bayes_p), ml(ml_p);
        rice::sim::BatchTruthAccumulator truth;
        cv::Mat binary;
        for (long long done = 0; done < batches;) {
          const rice::sim::SimFrame frame = sim.next_frame();
          truth.add(rice::sim::count_frame_truth(frame, rice::sim::draw_true_masses_mg(frame, mass_scatter, mass_rng))
                        .counts);
          for (rice::BatchAccumulator* acc : {&none, &bayes, &ml}) acc->begin_frame(-1, p.width, p.height);
          for (const rice_cli::ChainSingle& c : rice_cli::measure_chain_singles(frame.image, binary)) {
            rice::GrainSample g;
            g.length_mm = c.length_mm;
            g.area_mm2 = c.area_mm2;
            g.grain_class = c.grain_class;
            g.bbox_width_px = c.bbox_width_px;
            g.bbox_height_px = c.bbox_height_px;
            for (rice::BatchAccumulator* acc : {&none, &bayes, &ml}) acc->add_grain(g);
          }
          if (none.full()) {
            const rice::BatchReport rn = none.close_batch(false), rb = bayes.close_batch(false),
                                    rm = ml.close_batch(false);
            const rice::sim::BatchTruth rt = truth.close();
            add(summary, rn, rb, rm, rt, 100.0 * share);
            if (per_batch) {
              std::printf("  batch seed %.0f #%lld: flow %.3f uncorrected %.3f bayes %.3f (half-width %.3f: "
                          "sampling %.3f, model %.3f)\n",
                          seed, done, rt.population_broken_pct_count, rn.broken_pct_count,
                          rb.by_count_corrected.pct, rb.by_count_corrected.half_width,
                          rb.by_count_corrected.sampling_half_width, rb.by_count_corrected.model_half_width);
              std::fflush(stdout);  // a batch takes seconds: show it when it closes, also in a file
            }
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
      std::printf("  bayes 95 %% half-width: mean %.2f points = 2 sqrt(sampling + model), sampling %.2f, model %.2f;\n"
                  "  the sampling part alone would cover the flow in %.0f %% of batches;\n"
                  "  sd of the corrected figure over the batches %.3f points, stated se (rms) %.3f\n",
                  summary.bayes_half_width / n, summary.bayes_sampling_half_width / n,
                  summary.bayes_model_half_width / n, 100.0 * summary.covers_bayes_sampling / n,
                  n > 1 ? std::sqrt(std::max(0.0, (summary.bayes_sum2 - summary.bayes * summary.bayes / n) / (n - 1)))
                        : NAN,
                  std::sqrt(summary.bayes_var_stated / n));
      std::printf("  %-32s %10.2f %+10.2f %10.2f %13.0f%%\n", "miles-lantuejoul (eq. 2.23)", summary.ml / n,
                  summary.err_ml / n, summary.abs_ml / n, 100.0 * summary.covers_ml / n);
      std::printf("  by mass: measured - truth over the same singles: mean %+.2f, mean |err| %.2f points;\n"
                  "           bayes-corrected - flow by-mass truth: mean %+.2f points\n",
                  summary.mass_err_singles / n, summary.mass_abs_singles / n, summary.mass_err_population / n);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval batches: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
