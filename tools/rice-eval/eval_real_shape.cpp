// rice-eval real-shape: the shape model of thesis chapter 5 trained on real
// kernels (the real-kernel scene's whole kernels and cut pieces, as the chain
// finds and measures them) and judged leave-one-variety-out: per held-out
// variety, broken-vs-whole accuracy of the length rule, shape and the cascade
// for kernels within +-15 % of tau; then a blend of varieties, where one
// tau cannot be right for all of them (docs/real-kernels.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../common/cli.h"
#include "classify/cascade_rule.h"
#include "classify/length_rule.h"
#include "classify/shape_model.h"
#include "sim/real_kernel_scene.h"
#include "sim/scene_singles.h"
#include "stats/head_length_estimator.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

struct RealShapeSettings {
  std::string kernels;
  double kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm;
  double pixels_per_mm = 12.0;         // §4.2: the thesis's frame scale
  double coverage = 0.042;             // §4.4 Exp. 4.8: 250 kg/h
  double broken_fraction = 0.10;       // test lots: the simulator's default share of broken kernels
  double train_broken_fraction = 0.5;  // training flows: as many pieces as whole kernels (equal priors)
  long long train_frames = 60;
  long long frames = 150;
  long long seed = 1;
  long long k = 3;                 // Exp. 5.1
  long long size = 16;             // Exp. 5.5
  std::string estimator = "prop";  // Exp. 5.5: PROP did best
  double margin_mm = rice::CascadeParams().margin_mm;
  double band = 0.15;  // the issue's +-15 % of tau
  // Cascade variants: shape from tau - X up to tau + margin; the thesis's symmetric one and riceclassify's default.
  std::vector<std::string> margins_below_mm;
  std::string blend = "Basmati:0.5,Karacadag:0.5";
};

// One classified kernel's decisions: length, shape, and the cascade with each margin below tau.
struct Decisions {
  bool length = false, shape = false;
  std::vector<bool> cascade;
};

struct Tally {
  long n = 0, truth = 0, length = 0, shape = 0, ok_length = 0, ok_shape = 0;
  std::vector<long> cascade, ok_cascade;
  void add(bool truth_broken, const Decisions& d) {
    ++n;
    truth += truth_broken;
    length += d.length, shape += d.shape;
    ok_length += d.length == truth_broken, ok_shape += d.shape == truth_broken;
    cascade.resize(d.cascade.size()), ok_cascade.resize(d.cascade.size());
    for (size_t i = 0; i < d.cascade.size(); ++i)
      cascade[i] += d.cascade[i], ok_cascade[i] += d.cascade[i] == truth_broken;
  }
};

double pct(long a, long b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : NAN; }

struct Lot {
  std::vector<rice::sim::SceneSingle> singles;
  std::vector<double> head_length_mm;  // per variety of the photo set (the scene's truth)
  double head_length_auto_mm = NAN;    // riceclassify head-length-auto's estimate over the lot's measured singles
};

Lot run_scene(const RealShapeSettings& s, std::shared_ptr<const rice::sim::KernelPhotoSet> photos,
              const std::string& blend, double broken_fraction, long long frames, uint64_t seed) {
  rice::sim::RealSceneParams params;
  params.frame.pixels_per_mm = s.pixels_per_mm;
  params.frame.coverage = s.coverage;
  params.frame.broken_fraction = broken_fraction;
  params.kernels_pixels_per_mm = s.kernels_pixels_per_mm;
  params.blend = blend;
  rice::sim::RealKernelScene scene(std::move(photos), params, seed);
  rice::sim::SceneSinglesCollector collector(s.pixels_per_mm);
  rice::HeadLengthEstimator head;
  Lot lot;
  for (long long f = 0; f < frames; ++f)
    for (rice::sim::SceneSingle& k : collector.collect(scene.next_frame())) {
      head.add(k.length_mm);
      lot.singles.push_back(std::move(k));
    }
  lot.head_length_mm = scene.variety_head_length_mm();
  lot.head_length_auto_mm = head.estimate();
  return lot;
}

// A shape model trained on the singles of the varieties for which use[v] is true.
rice::ShapeModel train_on(const std::vector<Lot>& training, const std::vector<bool>& use,
                          const std::vector<rice::ShapeFeatureSpec>& features, int k) {
  std::vector<std::vector<cv::Point2d>> contours;
  std::vector<int> labels;
  for (size_t v = 0; v < training.size(); ++v)
    if (use[v])
      for (const rice::sim::SceneSingle& x : training[v].singles) {
        contours.push_back(x.contour_mm);
        labels.push_back(x.truth_broken ? 0 : 1);
      }
  rice::KnnModelParams knn;
  knn.k = k;
  return rice::train_shape_model({"broken", "head"}, "broken", features,
                                 rice::shape_feature_spaces(contours, labels, features, 2), knn);
}

Decisions decide(const rice::sim::SceneSingle& x, const rice::ShapeModel& model, rice::KnnEstimator estimator,
                 double tau_mm, double margin_mm, const std::vector<double>& margins_below) {
  rice::CascadeParams cascade;
  cascade.length.broken_threshold_mm = tau_mm;
  cascade.margin_mm = margin_mm;
  Decisions d;
  d.length = rice::classify_by_length(x.length_mm, cascade.length) == rice::GrainClass::broken;
  d.shape =
      rice::classify_by_posterior(rice::shape_posterior(model, x.contour_mm, estimator)[0]) == rice::GrainClass::broken;
  for (double below : margins_below) {
    cascade.margin_below_mm = below;
    d.cascade.push_back(rice::needs_shape(rice::ClassifyMethod::cascade, x.length_mm, cascade) ? d.shape : d.length);
  }
  return d;
}

std::string cascade_name(double margin_mm, double below_mm) {
  char text[96];
  if (below_mm > margin_mm)
    std::snprintf(text, sizeof text, "cascade, shape from tau - %.2f to tau + %.2f mm", below_mm, margin_mm);
  else
    std::snprintf(text, sizeof text, "cascade, shape within tau +- %.2f mm", margin_mm);
  return text;
}

}  // namespace

int run_real_shape(int argc, char** argv) {
  RealShapeSettings s;
  rice_cli::Options options(
      "rice-eval real-shape --kernels DIR [OPTION...]",
      "Trains the chapter 5 shape model (CCDC+CH+VEL, K-NN) on the real-kernel scene's singles as the default\n"
      "chain finds and measures them (SMOOTHHYBRIDHIST, post filters, LWC with learned limits, ROTATINGCALIPERS),\n"
      "labelled by the scene's truth (broken: shorter than 3/4 of its variety's median whole kernel), one training\n"
      "flow per variety. Leave one variety out: for each variety, a model trained on the others classifies a test\n"
      "lot of that variety alone (other seed) by the length rule (tau = 0.75 x the variety's median whole length),\n"
      "shape alone and the cascade (shape within margin of tau); accuracy is reported for the kernels within\n"
      "+-band of tau and for all. Then the --blend lot, tau from riceclassify head-length-auto's estimator over its\n"
      "measured singles, with a model trained on the varieties outside the blend and one trained on all.\n"
      "Prints Markdown tables.");
  options.text("kernels", "DIR", &s.kernels, "folder of single-kernel photos, one sub-folder per variety (required)")
      .real("kernels-pixels-per-mm", "V", &s.kernels_pixels_per_mm, "scale of the photos, photo pixels per mm")
      .real("pixels-per-mm", "V", &s.pixels_per_mm, "frame scale")
      .real("coverage", "V", &s.coverage, "share of the frame covered by kernels (0.042: the thesis's 250 kg/h)")
      .real("broken-fraction", "V", &s.broken_fraction, "share of kernels cut into pieces in the test lots")
      .real("train-broken-fraction", "V", &s.train_broken_fraction, "the same in the training flows")
      .integer("train-frames", "N", &s.train_frames, "frames of each variety's training flow")
      .integer("frames", "N", &s.frames, "frames of each test lot")
      .integer("seed", "S", &s.seed, "random seed (training S, tests S + 1, blend S + 2)")
      .integer("k", "N", &s.k, "neighbours (Exp. 5.1: 3)")
      .integer("size", "N", &s.size, "elements per shape feature (Exp. 5.5: 16)")
      .text("estimator", "NAME", &s.estimator, "K-NN posterior estimator (default prop)")
      .real("margin-mm", "X", &s.margin_mm, "cascade margin around tau, mm (riceclassify margin-mm)")
      .real("band", "F", &s.band, "accuracy band around tau, as a fraction of tau (0.15: +-15 %)")
      .texts("margin-below-mm", "X", &s.margins_below_mm,
             "cascades consulting shape from tau - X up to tau + margin, one per value (repeat; default 0, the "
             "thesis's symmetric margin, and riceclassify's margin-below-mm default)")
      .text("blend", "SPEC", &s.blend, "the mixed lot (empty: none)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  if (s.kernels.empty()) return options.error("--kernels DIR is required");
  if (s.frames < 1 || s.train_frames < 1) return options.error("--frames and --train-frames must be at least 1");
  if (s.seed < 0) return options.error("--seed must not be negative");
  if (s.k < 1 || s.size < 2) return options.error("--k must be at least 1 and --size at least 2");
  if (!(s.pixels_per_mm > 0.0)) return options.error("--pixels-per-mm must be positive");
  if (!(s.band > 0.0 && s.band < 1.0)) return options.error("--band must be in (0, 1)");
  std::vector<double> below;
  if (s.margins_below_mm.empty()) below = {0.0, rice::CascadeParams().margin_below_mm};
  for (const std::string& b : s.margins_below_mm) {
    char* end = nullptr;
    const double x = std::strtod(b.c_str(), &end);
    if (b.empty() || *end || !(x >= 0.0))
      return options.error("--margin-below-mm needs a number >= 0, not '" + b + "'");
    below.push_back(x);
  }
  try {
    const rice::KnnEstimator estimator = rice::knn_estimator_from_string(s.estimator);
    const int size = static_cast<int>(s.size);
    const std::vector<rice::ShapeFeatureSpec> features = {
        {rice::ShapeFeature::ccdc, size}, {rice::ShapeFeature::ch, size}, {rice::ShapeFeature::vel, size}};
    auto photos = std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(s.kernels));
    const std::vector<std::string>& varieties = photos->varieties;
    if (varieties.size() < 2) return options.error("leave-one-variety-out needs at least two varieties");
    const uint64_t seed = static_cast<uint64_t>(s.seed);
    std::vector<Lot> training, tests;
    for (const std::string& v : varieties) {
      training.push_back(run_scene(s, photos, v + ":1", s.train_broken_fraction, s.train_frames, seed));
      tests.push_back(run_scene(s, photos, v + ":1", s.broken_fraction, s.frames, seed + 1));
    }
    std::string below_text;
    for (double b : below) below_text += " | band: " + cascade_name(s.margin_mm, b);
    std::printf(
        "## Shape on real kernels: %s (%zu photos), %g px/mm frames, photos at %g px/mm, coverage %g; training: "
        "%lld frames per variety, broken fraction %g; tests: %lld frames, broken fraction %g; %s, K = %lld, "
        "CCDC+CH+VEL (%d each), margin %.2f mm, seed %lld\n\n",
        s.kernels.c_str(), photos->kernels.size(), s.pixels_per_mm, s.kernels_pixels_per_mm, s.coverage, s.train_frames,
        s.train_broken_fraction, s.frames, s.broken_fraction, rice::to_string(estimator), s.k, size, s.margin_mm,
        s.seed);
    std::printf("Training singles per variety (whole / cut):");
    for (size_t v = 0; v < varieties.size(); ++v) {
      long cut = 0;
      for (const auto& x : training[v].singles) cut += x.truth_broken;
      std::printf(" %s %ld / %ld;", varieties[v].c_str(), static_cast<long>(training[v].singles.size()) - cut, cut);
    }
    std::printf(
        "\n\n### Leave one variety out\n\n"
        "Model trained on the other varieties' training flows. tau = 0.75 x the held-out variety's median "
        "whole length (the scene's truth). Band: measured length within +-%.0f %% of tau. Accuracy: the "
        "share of kernels whose broken / whole call matches the truth.\n\n"
        "| held out | tau (mm) | band n | band broken | band: length | band: shape%s | all n | all: truth "
        "broken %% | all: length %% | all: shape %%",
        100.0 * s.band, below_text.c_str());
    for (double b : below) std::printf(" | all: %s %%", cascade_name(s.margin_mm, b).c_str());
    std::printf(" |\n|---|---|---|---|---|---|");
    for (size_t i = 0; i < 2 * below.size(); ++i) std::printf("---|");
    std::printf("---|---|---|---|\n");
    for (size_t v = 0; v < varieties.size(); ++v) {
      std::vector<bool> use(varieties.size(), true);
      use[v] = false;
      const rice::ShapeModel model = train_on(training, use, features, static_cast<int>(s.k));
      const double tau = 0.75 * tests[v].head_length_mm[v];  // §4.1
      Tally band, all;
      for (const auto& x : tests[v].singles) {
        const Decisions d = decide(x, model, estimator, tau, s.margin_mm, below);
        all.add(x.truth_broken, d);
        if (std::abs(x.length_mm - tau) <= s.band * tau) band.add(x.truth_broken, d);
      }
      std::printf("| %s | %.3f | %ld | %ld | %.2f | %.2f |", varieties[v].c_str(), tau, band.n, band.truth,
                  pct(band.ok_length, band.n), pct(band.ok_shape, band.n));
      for (size_t i = 0; i < below.size(); ++i) std::printf(" %.2f |", band.n ? pct(band.ok_cascade[i], band.n) : NAN);
      std::printf(" %ld | %.2f | %.2f | %.2f |", all.n, pct(all.truth, all.n), pct(all.length, all.n),
                  pct(all.shape, all.n));
      for (size_t i = 0; i < below.size(); ++i) std::printf(" %.2f |", all.n ? pct(all.cascade[i], all.n) : NAN);
      std::printf("\n");
      std::fflush(stdout);
    }
    if (!s.blend.empty()) {
      const std::vector<double> shares = rice::sim::parse_blend(s.blend, varieties);
      const Lot blend = run_scene(s, photos, s.blend, s.broken_fraction, s.frames, seed + 2);
      const double tau = 0.75 * blend.head_length_auto_mm;  // riceclassify head-length-auto=true
      std::printf(
          "\n### Blend %s\n\n"
          "%zu singles; tau = 0.75 x %.3f mm = %.3f mm (riceclassify head-length-auto's estimate over the "
          "lot's measured singles); per variety tau would be",
          s.blend.c_str(), blend.singles.size(), blend.head_length_auto_mm, tau);
      for (size_t v = 0; v < varieties.size(); ++v)
        if (shares[v] > 0) std::printf(" %s %.3f mm", varieties[v].c_str(), 0.75 * blend.head_length_mm[v]);
      std::printf(
          ". Broken %% by count of the singles; error = measured - truth (points); right: kernels whose call "
          "matches the truth.\n\n| model trained on | method | broken %% | truth %% | error | |error| / "
          "length's | right %% |\n|---|---|---|---|---|---|---|\n");
      for (const bool outside_only : {true, false}) {
        std::vector<bool> use(varieties.size(), true);
        std::string trained;
        for (size_t v = 0; v < varieties.size(); ++v) {
          if (outside_only && shares[v] > 0) use[v] = false;
          if (use[v]) trained += (trained.empty() ? "" : ", ") + varieties[v];
        }
        if (std::find(use.begin(), use.end(), true) == use.end()) continue;
        const rice::ShapeModel model = train_on(training, use, features, static_cast<int>(s.k));
        Tally t;
        for (const auto& x : blend.singles) t.add(x.truth_broken, decide(x, model, estimator, tau, s.margin_mm, below));
        const double truth = pct(t.truth, t.n), length_err = pct(t.length, t.n) - truth;
        auto row = [&](const std::string& method, long broken, long ok) {
          const double err = pct(broken, t.n) - truth;
          std::printf("| %s | %s | %.2f | %.2f | %+.2f | %.2f | %.2f |\n", trained.c_str(), method.c_str(),
                      pct(broken, t.n), truth, err, std::abs(err) / std::abs(length_err), pct(ok, t.n));
        };
        row("length", t.length, t.ok_length);
        row("shape", t.shape, t.ok_shape);
        for (size_t i = 0; i < below.size(); ++i)
          row(cascade_name(s.margin_mm, below[i]), t.cascade[i], t.ok_cascade[i]);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval real-shape: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
