// rice-eval cascade: the length rule against the length-then-shape cascade of
// thesis chapter 5 (Fig. 5.1) on simulated flows, by-count broken % against
// the simulator's truth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/cascade_rule.h"
#include "classify/shape_model.h"
#include "io/json_writer.h"
#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "shape/signature_start.h"
#include "sim/chute_sim.h"
#include "singles/lwc.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

const char* kCascadeHelp =
    "Usage: rice-eval cascade [OPTION...]\n"
    "Compares the length rule of thesis §4.1 with the cascade of chapter 5 (Fig. 5.1:\n"
    "length for kernels further than the margin from tau, the K-NN shape posterior of\n"
    "CCDC+CH+VEL for the others) on simulated flows whose broken ends are sharp\n"
    "(lib/sim cuts fragments with straight tilted lines). Each run simulates a training\n"
    "flow (its singles, labelled by the simulator's truth, train the shape model) and a\n"
    "test flow with other seeds; frames are segmented (SMOOTHHYBRIDHIST, post filters),\n"
    "singles found by LWC, measured as ricelength does (ROTATINGCALIPERS, sub-pixel boundary) and matched to truth "
    "kernels\n"
    "by centroid. Prints the by-count broken % of the matched singles by truth, by the\n"
    "length rule, by the cascade and by shape alone, and the errors.\n\n"
    "Flows (tau = 0.75 x 6.6 mm = 4.95 mm):\n"
    "  near-tau  30 % broken, fragments 0.60-0.75 of the head length: many kernels\n"
    "            just below tau\n"
    "  shoulder  30 % broken, fragments 0.65-0.80: a shoulder of fragments straddling\n"
    "            tau (those above tau are broken by shape, not by length)\n"
    "  default   the simulator's defaults (10 %, fragments 0.25-0.75)\n\n"
    "Options:\n"
    "  --flow NAME        near-tau, shoulder or default (repeat; default all three)\n"
    "  --runs N           independent train/test runs per flow (default 3)\n"
    "  --train-frames N   frames of each training flow (default 60)\n"
    "  --frames N         frames of each test flow (default 60)\n"
    "  --seed S           base seed (default 1)\n"
    "  --k N              neighbours (default 3, Exp. 5.1)\n"
    "  --estimator NAME   K-NN posterior estimator (default PROP, best in Exp. 5.5)\n"
    "  --margin-mm X      cascade margin above tau (and below, if wider; default 0.5)\n"
    "  --margin-below-mm X  how far below tau shape decides (default 2.0, riceclassify's)\n"
    "  --size N           elements per shape feature (default 16, Exp. 5.5)\n"
    "  --json             one JSON line per flow and run\n"
    "  -h, --help         this help\n";

struct FlowSpec {
  const char* name;
  double broken_fraction, broken_min_fraction, broken_max_fraction;
};
const FlowSpec kFlows[] = {
    {"near-tau", 0.30, 0.60, 0.75},
    {"shoulder", 0.30, 0.65, 0.80},
    {"default", 0.10, 0.25, 0.75},
};

struct MeasuredSingle {
  double length_mm = 0.0;
  std::vector<cv::Point2d> contour_mm;
  bool truth_broken = false;
};

// Singles of `frames` simulated frames matched to truth singles by centroid.
std::vector<MeasuredSingle> collect_singles(const rice::sim::SimParams& p, uint64_t seed, int frames) {
  rice::sim::ChuteSimulator sim(p, seed);
  std::vector<MeasuredSingle> out;
  cv::Mat binary;
  rice::KernelMeasureParams measure;
  measure.pixels_per_mm = p.pixels_per_mm;
  rice::LwcParams lwc;
  for (int f = 0; f < frames; ++f) {
    const rice::sim::SimFrame frame = sim.next_frame();
    rice::segment_smooth_hybrid_hist(frame.image, rice::SmoothHybridHistParams{}, binary);
    for (const rice::SegmentedObject& o : rice::extract_objects(binary, rice::PostFilterParams{})) {
      if (o.flag != rice::SegmentFlag::kept || !rice::detect_single(o.contour, lwc, p.pixels_per_mm).single) continue;
      const rice::sim::KernelTruth* match = nullptr;
      double best = 3.0;  // px
      for (const auto& k : frame.kernels) {
        const double d = cv::norm(k.centroid_px - o.centroid_px);
        if (d < best) best = d, match = &k;
      }
      if (!match || match->status != rice::sim::TruthStatus::single) continue;
      MeasuredSingle s;
      s.length_mm = rice::measure_kernel(frame.image, o.contour, o.area_px, measure).length_mm;
      s.contour_mm = rice::contour_in_mm(o.contour, p.pixels_per_mm);
      s.truth_broken = match->broken;
      out.push_back(std::move(s));
    }
  }
  return out;
}

struct RunResult {
  size_t singles = 0, in_margin = 0;
  double truth_pct = 0, length_pct = 0, cascade_pct = 0, shape_pct = 0;
  double length_kernel_acc = 0, cascade_kernel_acc = 0, shape_kernel_acc = 0;
};

int usage_error(const std::string& m) {
  std::fprintf(stderr, "rice-eval cascade: %s (see rice-eval cascade --help)\n", m.c_str());
  return 2;
}

}  // namespace

int run_cascade(int argc, char** argv) {
  std::vector<const FlowSpec*> flows;
  int runs = 3, train_frames = 60, frames = 60, size = 16;
  uint64_t seed = 1;
  bool json = false;
  rice::KnnModelParams knn;
  rice::KnnEstimator estimator = rice::KnnEstimator::prop;
  rice::CascadeParams cascade;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      auto number = [&](double min, double max) {
        const std::string v = value();
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end || !(x >= min && x <= max))
          throw std::invalid_argument(a + " needs a number in [" + std::to_string(min) + ", " + std::to_string(max) +
                                      "], not '" + v + "'");
        return x;
      };
      if (a == "-h" || a == "--help") {
        std::fputs(kCascadeHelp, stdout);
        return 0;
      } else if (a == "--flow") {
        const std::string v = value();
        const FlowSpec* found = nullptr;
        for (const FlowSpec& f : kFlows)
          if (v == f.name) found = &f;
        if (!found) throw std::invalid_argument("unknown flow '" + v + "' (near-tau, shoulder or default)");
        flows.push_back(found);
      } else if (a == "--runs") {
        runs = static_cast<int>(number(1, 1000));
      } else if (a == "--train-frames") {
        train_frames = static_cast<int>(number(1, 100000));
      } else if (a == "--frames") {
        frames = static_cast<int>(number(1, 100000));
      } else if (a == "--seed") {
        seed = static_cast<uint64_t>(number(0, 1e15));
      } else if (a == "--k") {
        knn.k = static_cast<int>(number(1, 1000));
      } else if (a == "--estimator") {
        estimator = rice::knn_estimator_from_string(value());
      } else if (a == "--margin-mm") {
        cascade.margin_mm = number(0, 100);
      } else if (a == "--margin-below-mm") {
        cascade.margin_below_mm = number(0, 100);
      } else if (a == "--size") {
        size = static_cast<int>(number(2, 1024));
      } else if (a == "--json") {
        json = true;
      } else {
        throw std::invalid_argument("unknown option '" + a + "'");
      }
    }
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  if (flows.empty())
    for (const FlowSpec& f : kFlows) flows.push_back(&f);

  try {
    const std::vector<rice::ShapeFeatureSpec> features = {
        {rice::ShapeFeature::ccdc, size}, {rice::ShapeFeature::ch, size}, {rice::ShapeFeature::vel, size}};
    const double tau = cascade.length.threshold_mm();
    if (!json)
      std::printf(
          "# tau = %.2f mm, shape from %.2f to %.2f mm, %s, K = %d, CCDC+CH+VEL (%d each); %d runs x (%d training + %d "
          "test frames) per flow\n"
          "# broken %% by count of the matched singles; error = measured - truth (points)\n"
          "%-9s %3s %7s %7s %8s %7s %7s %8s %8s %8s %8s\n",
          tau, cascade.shape_from_mm(), cascade.shape_to_mm(), rice::to_string(estimator), knn.k, size, runs,
          train_frames, frames, "flow", "run", "singles", "margin", "truth%", "length", "cascade", "shape", "err_len",
          "err_cas", "err_shp");
    for (const FlowSpec* flow : flows) {
      rice::sim::SimParams p;
      p.broken_fraction = flow->broken_fraction;
      p.broken_min_fraction = flow->broken_min_fraction;
      p.broken_max_fraction = flow->broken_max_fraction;
      double sum_err[3] = {0, 0, 0}, sum_abs[3] = {0, 0, 0}, sum_acc[3] = {0, 0, 0};
      for (int run = 0; run < runs; ++run) {
        const uint64_t run_seed = seed * 1000003u + static_cast<uint64_t>(run) * 2u;
        const std::vector<MeasuredSingle> train = collect_singles(p, run_seed, train_frames);
        std::vector<rice::LabelledVectors> spaces(features.size());
        for (const MeasuredSingle& s : train)
          for (size_t f = 0; f < features.size(); ++f)
            spaces[f].add(rice::compute_shape_feature(s.contour_mm, features[f]), s.truth_broken ? 0 : 1);
        for (auto& s : spaces) s.num_classes = 2;
        const rice::ShapeModel model = rice::train_shape_model({"broken", "head"}, "broken", features, spaces, knn);

        const std::vector<MeasuredSingle> test = collect_singles(p, run_seed + 1, frames);
        RunResult r;
        size_t truth = 0, by_length = 0, by_cascade = 0, by_shape = 0, ok_len = 0, ok_cas = 0, ok_shp = 0;
        for (const MeasuredSingle& s : test) {
          const double p_broken = rice::shape_posterior(model, s.contour_mm, estimator)[0];
          const bool shape_broken = rice::classify_by_posterior(p_broken) == rice::GrainClass::broken;
          const bool length_broken = rice::classify_by_length(s.length_mm, cascade.length) == rice::GrainClass::broken;
          const bool marginal = rice::needs_shape(rice::ClassifyMethod::cascade, s.length_mm, cascade);
          const bool cascade_broken = marginal ? shape_broken : length_broken;
          truth += s.truth_broken;
          by_length += length_broken;
          by_cascade += cascade_broken;
          by_shape += shape_broken;
          ok_len += length_broken == s.truth_broken;
          ok_cas += cascade_broken == s.truth_broken;
          ok_shp += shape_broken == s.truth_broken;
          r.in_margin += marginal;
        }
        r.singles = test.size();
        const double n = static_cast<double>(std::max<size_t>(1, r.singles));
        r.truth_pct = 100.0 * truth / n;
        r.length_pct = 100.0 * by_length / n;
        r.cascade_pct = 100.0 * by_cascade / n;
        r.shape_pct = 100.0 * by_shape / n;
        r.length_kernel_acc = 100.0 * ok_len / n;
        r.cascade_kernel_acc = 100.0 * ok_cas / n;
        r.shape_kernel_acc = 100.0 * ok_shp / n;
        const double err[3] = {r.length_pct - r.truth_pct, r.cascade_pct - r.truth_pct, r.shape_pct - r.truth_pct};
        const double acc[3] = {r.length_kernel_acc, r.cascade_kernel_acc, r.shape_kernel_acc};
        for (int m = 0; m < 3; ++m) sum_err[m] += err[m], sum_abs[m] += std::abs(err[m]), sum_acc[m] += acc[m];
        if (json) {
          rice::JsonLineWriter w;
          w.field("flow", flow->name).field("run", run).field("singles", static_cast<uint64_t>(r.singles));
          w.field("training_singles", static_cast<uint64_t>(train.size()));
          w.field("in_margin", static_cast<uint64_t>(r.in_margin)).field("truth_pct", r.truth_pct);
          w.field("length_pct", r.length_pct).field("cascade_pct", r.cascade_pct).field("shape_pct", r.shape_pct);
          w.field("length_kernel_acc", r.length_kernel_acc).field("cascade_kernel_acc", r.cascade_kernel_acc);
          w.field("shape_kernel_acc", r.shape_kernel_acc);
          std::printf("%s\n", w.str().c_str());
        } else {
          std::printf("%-9s %3d %7zu %7zu %8.2f %7.2f %7.2f %8.2f %+8.2f %+8.2f %+8.2f\n", flow->name, run, r.singles,
                      r.in_margin, r.truth_pct, r.length_pct, r.cascade_pct, r.shape_pct, err[0], err[1], err[2]);
        }
        std::fflush(stdout);
      }
      if (!json)
        std::printf("%-9s %s  mean error %+.2f / %+.2f / %+.2f, mean |error| %.2f / %.2f / %.2f, kernels right "
                    "%.2f / %.2f / %.2f %% (length / cascade / shape)\n",
                    flow->name, "all", sum_err[0] / runs, sum_err[1] / runs, sum_err[2] / runs, sum_abs[0] / runs,
                    sum_abs[1] / runs, sum_abs[2] / runs, sum_acc[0] / runs, sum_acc[1] / runs, sum_acc[2] / runs);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval cascade: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
