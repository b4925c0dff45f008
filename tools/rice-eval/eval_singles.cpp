// rice-eval singles: the LWC single-kernel detector of thesis §4.2 against
// the simulator's truth (Exp. 4.3 / 4.4, Tables 4.3 / 4.4) and the
// singles-error model of eq. 4.3-4.4 (Exp. 4.2, Table 4.2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "kernel_eval_common.h"
#include "length/kernel_measure.h"
#include "singles/lwc.h"
#include "eval/singles_error_model.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

struct SinglesSettings {
  std::vector<double> coverages{0.042, 0.10};  // §4.4 Exp. 4.8: 250 and 650 kg/h
  long frames = 150;
  double broken_fraction = 0.10;
  double pixels_per_mm = 12.0;
  long seed = 1;
  int corner_window = rice::LwcParams().corner_window;  // LWC's corner test window, pixels
};

// What the sweep needs of one object: LWC's rough measures and the truth.
struct ObjectRecord {
  double length_px, width_px, max_corner_coverage, length_mm;
  bool truth_single, truth_broken, no_kernel;
  bool overlapping;  // holds kernels drawn over each other: pixel area under 90 % of their areas' sum
};

struct Outcome {
  long tp = 0, fp = 0, fn = 0, tn = 0;
  long detected = 0, detected_broken = 0;
  double accuracy() const { return 1.0 - static_cast<double>(fp + fn) / std::max(1L, tp + fp + fn + tn); }
  double broken_pct() const { return 100.0 * detected_broken / std::max(1L, detected); }
};

Outcome evaluate(const std::vector<ObjectRecord>& records, double max_length_px, double max_width_px,
                 double corner_threshold, double tau_mm) {
  Outcome o;
  for (const ObjectRecord& r : records) {
    const bool single =
        r.length_px <= max_length_px && r.width_px <= max_width_px && r.max_corner_coverage <= corner_threshold;
    if (single && r.truth_single) ++o.tp;
    if (single && !r.truth_single) ++o.fp;
    if (!single && r.truth_single) ++o.fn;
    if (!single && !r.truth_single) ++o.tn;
    if (single) {
      ++o.detected;
      o.detected_broken += r.length_mm < tau_mm;
    }
  }
  return o;
}

std::vector<double> parse_list(const std::string& name, const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) values.push_back(parse_number(name, item, 0.001, 0.5));
  if (values.empty()) throw std::invalid_argument("--" + name + " needs at least one value");
  return values;
}

void run_coverage(const SinglesSettings& s, double coverage) {
  rice::sim::SimParams params;
  params.coverage = coverage;
  params.broken_fraction = s.broken_fraction;
  params.pixels_per_mm = s.pixels_per_mm;
  rice::sim::ChuteSimulator simulator(params, static_cast<uint64_t>(s.seed));
  rice::LwcParams lwc;
  lwc.corner_window = s.corner_window;
  rice::KernelMeasureParams measure;
  measure.pixels_per_mm = s.pixels_per_mm;
  const double tau_mm = 0.75 * params.head_length_mm;  // §4.1 length rule
  std::vector<ObjectRecord> records;
  long truth_singles = 0, truth_broken_singles = 0, flagged = 0;
  for (long f = 0; f < s.frames; ++f) {
    const rice::sim::SimFrame frame = simulator.next_frame();
    for (const MatchedObject& m : segment_and_match(frame, thesis_post_filters_at(s.pixels_per_mm))) {
      if (m.object.flag != rice::SegmentFlag::kept) {  // dust, obvious clumps and edge objects: filtered before LWC
        ++flagged;
        continue;
      }
      const rice::LwcResult r = rice::detect_single(m.object.contour, lwc, s.pixels_per_mm);
      ObjectRecord rec;
      rec.length_px = r.length_px;
      rec.width_px = r.width_px;
      rec.max_corner_coverage = r.max_corner_coverage;
      rec.length_mm = rice::measure_kernel(frame.image, m.object.contour, m.object.area_px, measure).length_mm;
      rec.truth_single = m.truth_single(frame);
      rec.no_kernel = m.truth.empty();
      rec.truth_broken = rec.truth_single && frame.kernels[static_cast<size_t>(m.truth[0])].broken;
      double truth_area_px = 0.0;
      for (int k : m.truth) truth_area_px += frame.kernels[static_cast<size_t>(k)].area_mm2 * s.pixels_per_mm * s.pixels_per_mm;
      rec.overlapping = m.truth.size() > 1 && m.object.area_px < 0.9 * truth_area_px;
      truth_singles += rec.truth_single;
      truth_broken_singles += rec.truth_broken;
      records.push_back(rec);
    }
  }
  const double truth_pct = 100.0 * truth_broken_singles / std::max(1L, truth_singles);
  const Outcome d = evaluate(records, lwc.max_length_mm * s.pixels_per_mm, lwc.max_width_mm * s.pixels_per_mm,
                             lwc.corner_threshold, tau_mm);
  long no_kernel = 0, fp_overlapping = 0;
  for (const auto& r : records) {
    no_kernel += r.no_kernel;
    const bool single = r.length_px <= lwc.max_length_mm * s.pixels_per_mm &&
                        r.width_px <= lwc.max_width_mm * s.pixels_per_mm && r.max_corner_coverage <= lwc.corner_threshold;
    fp_overlapping += single && !r.truth_single && r.overlapping;
  }
  std::printf("## Coverage %.3f: %ld frames, %zu objects reach LWC (%ld with no kernel centre: dust), %ld filtered "
              "before it (dust, clump, edge)\n\n",
              coverage, s.frames, records.size(), no_kernel, flagged);
  std::printf("Default LWC (8.2 mm = %.1f px, 2.7 mm = %.1f px, corner 75 %%): accuracy %.3f %% "
              "(thesis Table 4.4: 99.93-99.96 %%); TP %ld, FP %ld (touching taken as single), FN %ld (single "
              "rejected), TN %ld.\n",
              lwc.max_length_mm * s.pixels_per_mm, lwc.max_width_mm * s.pixels_per_mm, 100.0 * d.accuracy(), d.tp,
              d.fp, d.fn, d.tn);
  std::printf("Of the %ld false positives, %ld are kernels drawn over each other (object area under 90 %% of the "
              "kernels' summed area; the simulator places kernels independently, so they may overlap): accuracy "
              "without them %.3f %%.\n",
              d.fp, fp_overlapping,
              100.0 * (1.0 - static_cast<double>(d.fp - fp_overlapping + d.fn) /
                                 std::max<double>(1.0, static_cast<double>(records.size() - fp_overlapping))));
  std::printf("Broken %% (length rule, tau = %.2f mm): measured %.2f %% of %ld detected singles, truth %.2f %% of "
              "%ld truth singles; difference %+.2f points.\n",
              tau_mm, d.broken_pct(), d.detected, truth_pct, truth_singles, d.broken_pct() - truth_pct);
  const double singles_error_pct = 100.0 * (d.fp + d.fn) / std::max<size_t>(1, records.size());
  std::printf("Model (eq. 4.3-4.4, P = 95, B = %.2f): a %.3f %% singles error predicts %+.3f points.\n\n", truth_pct,
              singles_error_pct, rice::singles_error_effect_pct(truth_pct, 95.0, singles_error_pct));

  // Exp. 4.3: 7 x 7 x 7 sweep in steps of 3 px (length, width) and 1 % (corner).
  std::vector<double> lengths, widths, corners;
  for (int i = 0; i < 7; ++i) {
    lengths.push_back(90.0 + 3.0 * i);
    widths.push_back(24.0 + 3.0 * i);
    corners.push_back(0.72 + 0.01 * i);
  }
  double best_accuracy = -1.0, worst_accuracy = 2.0, min_pct = 1e9, max_pct = -1e9;
  double best_l = 0, best_w = 0, best_c = 0;
  double min_pct_wide = 1e9, max_pct_wide = -1e9;  // widths of at least 30 px (2.5 mm): above a kernel's width
  for (double c : corners)
    for (double l : lengths)
      for (double w : widths) {
        const Outcome o = evaluate(records, l, w, c, tau_mm);
        if (o.accuracy() > best_accuracy) {
          best_accuracy = o.accuracy();
          best_l = l, best_w = w, best_c = c;
        }
        worst_accuracy = std::min(worst_accuracy, o.accuracy());
        min_pct = std::min(min_pct, o.broken_pct());
        max_pct = std::max(max_pct, o.broken_pct());
        if (w >= 30.0) {
          min_pct_wide = std::min(min_pct_wide, o.broken_pct());
          max_pct_wide = std::max(max_pct_wide, o.broken_pct());
        }
      }
  std::printf("### Exp. 4.3 sweep (Table 4.3 form): length 90-108 px, width 24-42 px (steps of 3), corner 72-78 %%\n\n"
              "| range of broken %% | best accuracy | best LWC parameters (px, px, %%) | worst accuracy | thesis (US "
              "Long) |\n|---|---|---|---|---|\n| %.2f | %.3f %% | (%.0f, %.0f, %.0f) | %.3f %% | range 0.09, "
              "99.97 %%, (90, 33, 75) |\n\n",
              max_pct - min_pct, 100.0 * best_accuracy, best_l, best_w, 100.0 * best_c, 100.0 * worst_accuracy);
  std::printf("Range of broken %% over the sweep with widths >= 30 px (a kernel is 24 px wide, so narrower limits "
              "reject most singles): %.2f points.\n\n",
              max_pct_wide - min_pct_wide);
  std::printf("Accuracy (%%) at corner 75 %% (Fig. 4.9 / 4.10 layer), rows length px, columns width px:\n\n| L \\ W |");
  for (double w : widths) std::printf(" %.0f |", w);
  std::printf("\n|---|");
  for (size_t i = 0; i < widths.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (double l : lengths) {
    std::printf("| %.0f |", l);
    for (double w : widths) std::printf(" %.2f |", 100.0 * evaluate(records, l, w, 0.75, tau_mm).accuracy());
    std::printf("\n");
  }
  std::printf("\nBroken %% at corner 75 %% (Fig. 4.8 layer):\n\n| L \\ W |");
  for (double w : widths) std::printf(" %.0f |", w);
  std::printf("\n|---|");
  for (size_t i = 0; i < widths.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (double l : lengths) {
    std::printf("| %.0f |", l);
    for (double w : widths) std::printf(" %.2f |", evaluate(records, l, w, 0.75, tau_mm).broken_pct());
    std::printf("\n");
  }
  std::printf("\n");
}

}  // namespace

int run_singles(int argc, char** argv) {
  SinglesSettings s;
  const std::vector<EvalOption> options{
      {"coverages", "LIST", "comma-separated simulated coverages [0.042,0.10]",
       [&](const std::string& v) { s.coverages = parse_list("coverages", v); }},
      {"frames", "N", "simulated frames per coverage [150]",
       [&](const std::string& v) { s.frames = parse_count("frames", v, 1, 100000); }},
      {"broken-fraction", "V", "simulated share of broken kernels [0.10]",
       [&](const std::string& v) { s.broken_fraction = parse_number("broken-fraction", v, 0, 1); }},
      {"pixels-per-mm", "V", "simulated scale [12]",
       [&](const std::string& v) { s.pixels_per_mm = parse_number("pixels-per-mm", v, 4, 100); }},
      {"seed", "S", "random seed [1]", [&](const std::string& v) { s.seed = parse_count("seed", v, 0, 1L << 40); }},
      {"corner-window", "N", "the corner test's window, N x N pixels, odd; 0: by the scale (ricesingles corner-window) [0]",
       [&](const std::string& v) {
         s.corner_window = static_cast<int>(parse_count("corner-window", v, 0, 99));
         if (s.corner_window != 0 && s.corner_window % 2 == 0)
           throw std::invalid_argument("--corner-window must be odd, or 0 (by the scale)");
       }},
  };
  bool help = false;
  if (!parse_eval_options(argc, argv, options, &help, "singles")) return 2;
  if (help) {
    std::printf(
        "Usage: rice-eval singles [OPTION...]\n"
        "Prints, as Markdown, the singles-error model of thesis eq. 4.3-4.4 (Table 4.2) and,\n"
        "on simulated flows at each coverage, the accuracy of the LWC detector of §4.2 against\n"
        "the simulator's truth (an object is truly single when it holds exactly one kernel\n"
        "centre and that kernel touches nothing), with its parameter sweep in the form of\n"
        "Exp. 4.3 / 4.4 (accuracy and the range of broken %% over the sweep).\n");
    print_eval_options(options);
    return 0;
  }
  try {
    std::printf("## Table 4.2: error in broken %% from singles-detection error (eq. 4.3-4.4, B = 10, P = 95)\n\n"
                "| error in singles detection (%%) | error in %% broken | thesis |\n|---|---|---|\n");
    const double thesis[] = {-0.09, -0.19, -0.28, -0.37, -0.45, -0.54, -0.62, -0.70, -0.79, -0.87};
    for (int delta = 1; delta <= 10; ++delta) {
      std::printf("| %.1f | %+.2f | %+.2f |\n", static_cast<double>(delta),
                  rice::singles_error_effect_pct(10.0, 95.0, delta), thesis[delta - 1]);
    }
    std::printf("\n");
    for (double coverage : s.coverages) run_coverage(s, coverage);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval singles: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
