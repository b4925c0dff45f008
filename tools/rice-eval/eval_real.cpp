// rice-eval real: the chain the elements run at their defaults (ricesegment,
// ricesingles, ricelength, riceclassify's length rule) on the real-kernel scene
// (lib/sim/real_kernel_scene.h: frames composed from photographed kernels),
// one variety at a time, against the scene's truth (docs/real-kernels.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../common/cli.h"
#include "classify/length_rule.h"
#include "kernel_eval_common.h"
#include "length/kernel_measure.h"
#include "sim/real_kernel_scene.h"
#include "singles/lwc.h"
#include "singles/singles_limits.h"
#include "stats/head_length_estimator.h"
#include "stats/median.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

struct RealSettings {
  std::string kernels;  // the photo folder (required)
  double kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm;
  double pixels_per_mm = 12.0;    // §4.2: the thesis's frame scale
  double coverage = 0.042;        // §4.4 Exp. 4.8: 250 kg/h
  double broken_fraction = 0.10;  // the simulator's default share of broken kernels
  long long frames = 150;
  long long seed = 1;
  std::string varieties;  // comma-separated; empty: every variety of the folder; "none": no single variety
  std::string blend;      // a mixed lot, as RealSceneParams::blend
  std::string restore_corners;  // "yes" / "no": the sub-pixel boundary's corner restoration; empty: ricelength's default
  std::string photo_rim;        // "yes" / "no": RealSceneParams::photo_rim; empty: the scene's default
  std::string monolayer;        // "yes" / "no": RealSceneParams::monolayer; empty: the scene's default
  std::string false_singles_dir;  // non-empty: a PNG crop of every false single (learned limits) goes here
  std::string candidates_csv;     // non-empty: one line per object reaching LWC (its rough measures and truth)
  double corner_side_max_mm = rice::KernelMeasureParams().corner_side_max_mm;  // corner restoration's side lines
  long long corner_window = rice::LwcParams().corner_window;  // LWC's corner test window, pixels
};

// One lot: a variety alone ("Arborio:1") or a blend.
struct Lot {
  std::string name;
  std::string blend;
};

// One object reaching LWC (kept by the post filters).
struct ReachingObject {
  rice::LwcResult learned;  // with the limits learned from the earlier frames (ricesingles' default)
  rice::LwcResult fixed;    // with the thesis's fixed 8.2 / 2.7 mm
  bool truth_single = false;
  int truth_kernels = 0;            // truth centroids inside the object
  bool overlapping = false;         // kernels drawn over each other: object area under 90 % of their truth areas' sum
  bool limits_learned = false;      // the learned limits were in use (not the warm-up ones) in this frame
  double truth_length_mm = NAN;     // truth singles only
  double truth_width_mm = NAN;      // truth singles only
  bool truth_broken = false;        // truth singles only: broken by the standards' definition
  int break_type = -1;              // truth singles only: the cut's BreakType (kernel_cut.h), -1 uncut
  double measured_length_mm = NAN;  // ricelength's default measure; only for objects detected single by either
};

// Where the truth singles in view end up.
struct TruthSingleFate {
  long in_view = 0, broken_in_view = 0;
  long dust = 0, clump = 0, edge = 0, not_segmented = 0;  // not reaching LWC
  long reaching = 0;
};

struct LotResult {
  Lot lot;
  std::vector<ReachingObject> objects;
  TruthSingleFate fate;
  rice::SinglesLimits final_limits;                    // learned after the last frame
  double whole_length_mm = NAN, whole_width_mm = NAN;  // the estimator's whole kernel
  double head_length_mm = NAN;                         // median truth length of the whole kernels in view
  long frames = 0;
  std::vector<double> learned_length_limit_mm;  // per frame with learned limits: the length limit in use
};

// Counts of one limits mode on the objects reaching LWC.
struct SinglesCounts {
  long tp = 0, fp = 0, fn = 0;  // fn: truth singles reaching LWC, rejected
  long fn_too_long = 0, fn_too_wide = 0, fn_corner = 0;
  long fn_unlearned = 0;  // of fn: while the learned mode still used the fixed fallback
  long fp_no_kernel = 0, fp_several = 0, fp_overlapping = 0, fp_one_not_single = 0;
  long detected_broken = 0;  // detected singles shorter than tau
};

SinglesCounts count_singles(const LotResult& r, bool learned, double tau_mm) {
  SinglesCounts c;
  for (const ReachingObject& o : r.objects) {
    const rice::LwcResult& d = learned ? o.learned : o.fixed;
    if (d.single) {
      if (o.truth_single)
        ++c.tp;
      else {
        ++c.fp;
        if (o.truth_kernels == 0)
          ++c.fp_no_kernel;
        else if (o.truth_kernels > 1) {
          ++c.fp_several;
          c.fp_overlapping += o.overlapping;
        } else
          ++c.fp_one_not_single;
      }
      c.detected_broken += o.measured_length_mm < tau_mm;
    } else if (o.truth_single) {
      ++c.fn;
      c.fn_unlearned += learned && !o.limits_learned;
      if (d.corner_count > 0)
        ++c.fn_corner;  // reasons may overlap; counted in this order
      else if (d.too_long)
        ++c.fn_too_long;
      else if (d.too_wide)
        ++c.fn_too_wide;
    }
  }
  return c;
}

double ratio(long a, long b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : NAN; }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

LotResult run_lot(const RealSettings& s, std::shared_ptr<const rice::sim::KernelPhotoSet> photos, const Lot& lot) {
  rice::sim::RealSceneParams params;
  params.frame.pixels_per_mm = s.pixels_per_mm;
  params.frame.coverage = s.coverage;
  params.frame.broken_fraction = s.broken_fraction;
  params.kernels_pixels_per_mm = s.kernels_pixels_per_mm;
  params.blend = lot.blend;
  if (!s.photo_rim.empty()) params.photo_rim = s.photo_rim == "yes";
  if (!s.monolayer.empty()) params.monolayer = s.monolayer == "yes";
  rice::sim::RealKernelScene scene(std::move(photos), params, static_cast<uint64_t>(s.seed));

  // ricesegment: the mm² limits at the frame's (uniform) scale.
  const rice::PostFilterParams filters =
      rice::post_filter_params_in_px(rice::PostFilterAreasMm2{}, 1.0 / (s.pixels_per_mm * s.pixels_per_mm));
  rice::LwcParams fixed_params;  // ricesingles' max-length-mm / max-width-mm defaults: 8.2 / 2.7 mm
  fixed_params.corner_window = static_cast<int>(s.corner_window);  // the learned limits keep it too
  rice::SinglesLimitsEstimator estimator;
  rice::KernelMeasureParams measure;  // ricelength's default: ROTATINGCALIPERS on the sub-pixel boundary
  measure.pixels_per_mm = s.pixels_per_mm;
  if (!s.restore_corners.empty()) measure.edge.restore_corners = s.restore_corners == "yes";
  measure.corner_side_max_mm = s.corner_side_max_mm;

  LotResult r;
  r.lot = lot;
  r.frames = static_cast<long>(s.frames);
  FILE* candidates = s.candidates_csv.empty() ? nullptr : std::fopen(s.candidates_csv.c_str(), "a");
  std::vector<double> whole_truth_lengths_mm;
  for (long long f = 0; f < s.frames; ++f) {
    const rice::sim::SimFrame frame = scene.next_frame();
    for (const rice::sim::KernelTruth& k : frame.kernels) {
      if (!k.broken) whole_truth_lengths_mm.push_back(k.length_mm);
      if (k.status != rice::sim::TruthStatus::single) continue;
      ++r.fate.in_view;
      r.fate.broken_in_view += k.broken;
    }
    // As gst_rice_singles_process: the limits learned from the frames before this one.
    const rice::LwcParams learned_params = estimator.lwc_params(fixed_params);
    const bool limits_learned = estimator.learned();
    if (limits_learned) r.learned_length_limit_mm.push_back(learned_params.max_length_mm);
    std::vector<bool> seen(frame.kernels.size(), false);
    for (const MatchedObject& m : segment_and_match(frame, filters)) {
      const bool truth_single = m.truth_single(frame);
      for (int k : m.truth) seen[static_cast<size_t>(k)] = true;
      if (m.object.flag != rice::SegmentFlag::kept) {
        if (truth_single) {
          r.fate.dust += m.object.flag == rice::SegmentFlag::dust;
          r.fate.clump += m.object.flag == rice::SegmentFlag::clump;
          r.fate.edge += m.object.flag == rice::SegmentFlag::edge;
        }
        continue;
      }
      ReachingObject o;
      o.learned = rice::detect_single(m.object.contour, learned_params, s.pixels_per_mm);
      if (o.learned.corner_count == 0) estimator.add(o.learned.length_mm, o.learned.width_mm);
      o.fixed = rice::detect_single(m.object.contour, fixed_params, s.pixels_per_mm);
      o.truth_single = truth_single;
      o.truth_kernels = static_cast<int>(m.truth.size());
      o.limits_learned = limits_learned;
      double truth_area_px = 0.0;
      for (int k : m.truth)
        truth_area_px += frame.kernels[static_cast<size_t>(k)].area_mm2 * s.pixels_per_mm * s.pixels_per_mm;
      o.overlapping = m.truth.size() > 1 && m.object.area_px < 0.9 * truth_area_px;
      if (truth_single) {
        const rice::sim::KernelTruth& k = frame.kernels[static_cast<size_t>(m.truth[0])];
        o.truth_length_mm = k.length_mm;
        o.truth_width_mm = k.width_mm;
        o.truth_broken = k.broken;
        o.break_type = k.break_type;
        ++r.fate.reaching;
      }
      if (o.learned.single || o.fixed.single)
        o.measured_length_mm = rice::measure_kernel(frame.image, m.object.contour, m.object.area_px, measure).length_mm;
      if (candidates && o.learned.corner_count == 0)
        std::fprintf(candidates, "%s,%lld,%d,%.4f,%.4f,%.1f,%d,%d,%d,%d\n", lot.name.c_str(), f, o.truth_kernels,
                     o.learned.length_mm, o.learned.width_mm, m.object.area_px, o.truth_single, o.overlapping,
                     o.learned.single, o.limits_learned);
      if (!s.false_singles_dir.empty() && o.learned.single && !o.truth_single) {
        const int pad = 12;
        const cv::Rect roi = (m.object.bbox + cv::Size(2 * pad, 2 * pad) - cv::Point(pad, pad)) &
                             cv::Rect(0, 0, frame.image.cols, frame.image.rows);
        cv::Mat crop, big;
        cv::cvtColor(frame.image(roi), crop, cv::COLOR_GRAY2BGR);
        cv::resize(crop, big, cv::Size(), 6, 6, cv::INTER_NEAREST);
        std::vector<cv::Point> outline;
        for (const cv::Point& q : m.object.contour) outline.push_back((q - roi.tl()) * 6 + cv::Point(3, 3));
        cv::polylines(big, outline, true, cv::Scalar(0, 0, 255), 1);
        char name[160];
        std::snprintf(name, sizeof name, "%s/%s_f%03lld_n%d%s_L%.2f_W%.2f.png", s.false_singles_dir.c_str(),
                      lot.name.c_str(), f, o.truth_kernels, o.overlapping ? "_overlap" : "", o.learned.length_mm,
                      o.learned.width_mm);
        cv::imwrite(name, big);
      }
      r.objects.push_back(o);
    }
    for (size_t k = 0; k < frame.kernels.size(); ++k)
      if (frame.kernels[k].status == rice::sim::TruthStatus::single && !seen[k]) ++r.fate.not_segmented;
  }
  if (candidates) std::fclose(candidates);
  r.final_limits = estimator.limits(fixed_params);
  r.whole_length_mm = estimator.whole_length_mm();
  r.whole_width_mm = estimator.whole_width_mm();
  if (!whole_truth_lengths_mm.empty()) r.head_length_mm = rice::median_of(whole_truth_lengths_mm);
  return r;
}

double tau_of(const LotResult& r) {
  rice::LengthRuleParams rule;
  rule.head_length_mm = r.head_length_mm;
  return rule.threshold_mm();  // §4.1: 0.75 x the head length
}

// Calls row(lot, learned, counts) for each lot with the learned, then the fixed limits.
template <class Row>
void for_each_row(const std::vector<LotResult>& results, Row row) {
  for (const LotResult& r : results)
    for (bool learned : {true, false}) row(r, learned, count_singles(r, learned, tau_of(r)));
}

void print_singles(const std::vector<LotResult>& results) {
  std::printf(
      "### Singles per variety\n\n"
      "A truth single: an object holding exactly one truth kernel centroid, that kernel's status single (touching "
      "nothing, inside the frame). TP: detected single and truth single; FP: detected single, not truth single. "
      "Recall (reaching) = TP / truth singles among the objects kept by the post filters (those LWC sees); recall "
      "(in view) = TP / every truth single in view (also those the segmentation or post filters lose); precision = "
      "TP / detected singles.\n\n"
      "| variety | limits | truth singles in view | reaching LWC | detected | TP | FP | FN (reaching) | recall "
      "(reaching) | recall (in view) | precision | limits at the end (L x W mm) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for_each_row(results, [](const LotResult& r, bool learned, const SinglesCounts& c) {
    char limits_text[96];
    if (learned)
      std::snprintf(limits_text, sizeof limits_text, "%.2f x %.2f (%s; whole kernel %.2f x %.2f)",
                    r.final_limits.max_length_mm, r.final_limits.max_width_mm,
                    r.final_limits.learned ? "learned" : "not learned: fixed", r.whole_length_mm, r.whole_width_mm);
    else
      std::snprintf(limits_text, sizeof limits_text, "%.2f x %.2f", rice::LwcParams().max_length_mm,
                    rice::LwcParams().max_width_mm);
    std::printf("| %s | %s | %ld | %ld | %ld | %ld | %ld | %ld | %.4f | %.4f | %.4f | %s |\n", r.lot.name.c_str(),
                learned ? "learned" : "fixed", r.fate.in_view, r.fate.reaching, c.tp + c.fp, c.tp, c.fp, c.fn,
                ratio(c.tp, r.fate.reaching), ratio(c.tp, r.fate.in_view), ratio(c.tp, c.tp + c.fp), limits_text);
  });
  std::printf(
      "\nWhere truth singles are lost and what the false singles hold. Before LWC: flagged dust, clump (area over "
      "the clump limit) or edge by the post filters, or in no object (centroid outside every segmented outline). "
      "Rejected by LWC, one reason each, in this order: a corner, too long, too wide. False singles: no truth "
      "centroid (dust, or a piece of a kernel whose centroid lies elsewhere), several centroids (touching or "
      "overlapping kernels; of them, overlapping: the object's area under 90 %% of the kernels' summed truth area, "
      "kernels drawn over each other, which only --monolayer no allows, as the synthetic scene does), one centroid "
      "of a kernel "
      "not single (its partner's centroid outside the object). Rejected while unlearned: truth singles rejected "
      "while ricesingles still used its warm-up limits, 12 x 4.5 mm (fewer than 200 candidates so far).\n\n"
      "| variety | limits | lost: dust | lost: clump | lost: edge | lost: no object | rejected: corner | rejected: too "
      "long | rejected: too wide | rejected while unlearned | FP: no centroid | FP: several | FP: several, "
      "overlapping | FP: one, not single |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for_each_row(results, [](const LotResult& r, bool learned, const SinglesCounts& c) {
    std::printf("| %s | %s | %ld | %ld | %ld | %ld | %ld | %ld | %ld | %s | %ld | %ld | %ld | %ld |\n",
                r.lot.name.c_str(), learned ? "learned" : "fixed", r.fate.dust, r.fate.clump, r.fate.edge,
                r.fate.not_segmented, c.fn_corner, c.fn_too_long, c.fn_too_wide,
                learned ? std::to_string(c.fn_unlearned).c_str() : "-", c.fp_no_kernel, c.fp_several, c.fp_overlapping,
                c.fp_one_not_single);
  });
  std::printf(
      "\nTruth singles rejected by LWC with the learned limits as too long or too wide (no corner): the median "
      "truth length and width (mm) of those rejected, and the median rough LWC length and width (the principal-axis "
      "extent of the pixel squares, what the limits are compared with) of those rejected and of all truth singles "
      "reaching LWC.\n\n"
      "| variety | too long n | truth L | rough L | too wide n | truth W | rough W | all: truth L | all: rough L | "
      "all: truth W | all: rough W |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const LotResult& r : results) {
    std::vector<double> long_truth, long_rough, wide_truth, wide_rough, truth_l, rough_l, truth_w, rough_w;
    for (const ReachingObject& o : r.objects) {
      if (!o.truth_single) continue;
      truth_l.push_back(o.truth_length_mm);
      rough_l.push_back(o.learned.length_mm);
      truth_w.push_back(o.truth_width_mm);
      rough_w.push_back(o.learned.width_mm);
      if (o.learned.single || o.learned.corner_count > 0) continue;
      if (o.learned.too_long) {
        long_truth.push_back(o.truth_length_mm);
        long_rough.push_back(o.learned.length_mm);
      } else if (o.learned.too_wide) {
        wide_truth.push_back(o.truth_width_mm);
        wide_rough.push_back(o.learned.width_mm);
      }
    }
    std::printf("| %s | %zu | %.2f | %.2f | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", r.lot.name.c_str(),
                long_truth.size(), rice::median_of(long_truth), rice::median_of(long_rough), wide_truth.size(),
                rice::median_of(wide_truth), rice::median_of(wide_rough), rice::median_of(truth_l),
                rice::median_of(rough_l), rice::median_of(truth_w), rice::median_of(rough_w));
  }
  std::printf(
      "\nThe learned length limit over the frames in which it was in use (after the warm-up): its quantiles (mm), "
      "and the frames in which it moved by more than 10 %% from the frame before (the estimator taking another length "
      "mode as the whole kernel).\n\n"
      "| variety | frames | min | 10 %% | median | 90 %% | max | jumps over 10 %% |\n|---|---|---|---|---|---|---|---|\n");
  for (const LotResult& r : results) {
    const std::vector<double>& l = r.learned_length_limit_mm;
    long jumps = 0;
    for (size_t i = 1; i < l.size(); ++i) jumps += std::abs(l[i] - l[i - 1]) > 0.1 * l[i - 1];
    std::vector<double> sorted = l;
    std::sort(sorted.begin(), sorted.end());
    const auto q = [&](double share) {
      return sorted.empty() ? NAN : sorted[static_cast<size_t>(std::lround(share * double(sorted.size() - 1)))];
    };
    std::printf("| %s | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %ld |\n", r.lot.name.c_str(), l.size(), q(0.0),
                q(0.1), q(0.5), q(0.9), q(1.0), jumps);
  }
  std::printf("\n");
}

void print_length(const std::vector<LotResult>& results) {
  std::printf(
      "### Length on real outlines\n\n"
      "Measured length (ROTATINGCALIPERS on the sub-pixel boundary, ricelength's default) minus the truth length "
      "(the Feret length of definition A, the half-level iso-contour of the photo mask blurred by a Gaussian of "
      "sigma 0.7 photo px; for cut pieces that outline cut by the exact break; docs/real-kernels.md), in mm, over the objects detected single with the learned limits "
      "that are truth singles; uncut photo kernels (whole) and cut pieces separately, and the cut pieces by break "
      "type. Mean / sd.\n\n"
      "| variety | whole n | whole mean (mm) | whole sd (mm) | cut n | cut mean (mm) | cut sd (mm) | straight n | "
      "straight mean / sd | slanted n | slanted mean / sd | jagged n | jagged mean / sd |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const LotResult& r : results) {
    std::vector<double> whole, cut, by_type[3];
    for (const ReachingObject& o : r.objects) {
      if (!(o.learned.single && o.truth_single)) continue;
      const double error = o.measured_length_mm - o.truth_length_mm;
      (o.break_type >= 0 ? cut : whole).push_back(error);
      if (o.break_type >= 0 && o.break_type < 3) by_type[o.break_type].push_back(error);
    }
    const SampleMoments w = sample_moments(whole), c = sample_moments(cut);
    std::printf("| %s | %zu | %+.4f | %.4f | %zu | %+.4f | %.4f |", r.lot.name.c_str(), w.n, w.mean, w.sd, c.n,
                c.mean, c.sd);
    for (const std::vector<double>& errors : by_type) {
      const SampleMoments t = sample_moments(errors);
      std::printf(" %zu | %+.4f / %.4f |", t.n, t.mean, t.sd);
    }
    std::printf("\n");
  }
  std::printf("\n");
}

// riceclassify head-length-auto's head length at the end of the lot: the
// HeadLengthEstimator fed, in arrival order, the measured lengths of the
// objects detected single with the learned limits (what ricelength passes on).
double learned_head_length_mm(const LotResult& r) {
  rice::HeadLengthEstimator estimator;
  for (const ReachingObject& o : r.objects)
    if (o.learned.single) estimator.add(o.measured_length_mm);
  return estimator.estimate();
}

void print_broken(const std::vector<LotResult>& results) {
  std::printf(
      "### Broken %% on the real scene\n\n"
      "By count. Measured: the length rule (broken when shorter than tau) on the detected singles' measured "
      "lengths. tau = 0.75 x the head length, the head length being the median truth length of the lot's whole "
      "(uncut) kernels in view over the run's frames. Truth: the broken (cut) share among the truth singles in "
      "view. Error = measured - truth, in points. Learned head length: riceclassify head-length-auto's estimate "
      "(HeadLengthEstimator) over the lot's detected singles (learned limits) at the end of the lot, and the broken "
      "%% of the same singles with its tau.\n\n"
      "| variety | head length (mm) | tau (mm) | truth singles in view | truth broken %% | detected (learned) | "
      "measured %% (learned) | error (learned) | detected (fixed) | measured %% (fixed) | error (fixed) | "
      "learned head length (mm) | measured %% (learned limits, learned tau) | error |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const LotResult& r : results) {
    const double tau = tau_of(r);
    const double truth_pct = 100.0 * ratio(r.fate.broken_in_view, r.fate.in_view);
    const SinglesCounts l = count_singles(r, true, tau), f = count_singles(r, false, tau);
    const double learned_pct = 100.0 * ratio(l.detected_broken, l.tp + l.fp);
    const double fixed_pct = 100.0 * ratio(f.detected_broken, f.tp + f.fp);
    const double head_auto = learned_head_length_mm(r);
    rice::LengthRuleParams rule;
    rule.head_length_mm = head_auto;
    const SinglesCounts a = std::isfinite(head_auto) ? count_singles(r, true, rule.threshold_mm()) : SinglesCounts{};
    const double auto_pct = std::isfinite(head_auto) ? 100.0 * ratio(a.detected_broken, a.tp + a.fp) : NAN;
    std::printf("| %s | %.3f | %.3f | %ld | %.2f | %ld | %.2f | %+.2f | %ld | %.2f | %+.2f | %.3f | %.2f | %+.2f |\n",
                r.lot.name.c_str(), r.head_length_mm, tau, r.fate.in_view, truth_pct, l.tp + l.fp, learned_pct,
                learned_pct - truth_pct, f.tp + f.fp, fixed_pct, fixed_pct - truth_pct, head_auto, auto_pct,
                auto_pct - truth_pct);
  }
  std::printf("\n");
}

}  // namespace

int run_real(int argc, char** argv) {
  RealSettings s;
  rice_cli::Options options(
      "rice-eval real --kernels DIR [OPTION...]",
      "Runs the real-kernel scene (frames composed from single-kernel photos, docs/real-kernels.md) through the\n"
      "chain at the elements' defaults: SMOOTHHYBRIDHIST segmentation, the post filters' default mm² limits at\n"
      "the frame's scale, LWC with limits learned from the flow as ricesingles does (and, for comparison, with the\n"
      "fixed 8.2 / 2.7 mm on the same objects), the default length measure and the length rule with tau = 0.75 x\n"
      "the median truth length of the lot's whole kernels. Each variety is run alone (a fresh scene and learned\n"
      "limits, the same seed), then the --blend lot if given. Prints, as Markdown: singles recall and precision\n"
      "against the scene's truth, length error on whole and cut kernels, and broken % by count.");
  options.text("kernels", "DIR", &s.kernels, "folder of single-kernel photos, one sub-folder per variety (required)")
      .real("kernels-pixels-per-mm", "V", &s.kernels_pixels_per_mm, "scale of the photos, photo pixels per mm")
      .real("pixels-per-mm", "V", &s.pixels_per_mm, "frame scale")
      .real("coverage", "V", &s.coverage, "share of the frame covered by kernels (0.042: the thesis's 250 kg/h)")
      .real("broken-fraction", "V", &s.broken_fraction, "share of kernels cut into broken pieces, by count")
      .integer("frames", "N", &s.frames, "frames per lot")
      .integer("seed", "S", &s.seed, "random seed (the same for every lot)")
      .text("varieties", "LIST", &s.varieties,
            "comma-separated varieties to run one at a time (default: every variety of --kernels; none: no "
            "single-variety lot)")
      .text("blend", "SPEC", &s.blend, "also run a mixed lot of these shares, e.g. Basmati:0.5,Karacadag:0.5")
      .text("restore-corners", "yes|no", &s.restore_corners,
            "length: restore the sub-pixel boundary's sharp corners (default: as ricelength)")
      .text("photo-rim", "yes|no", &s.photo_rim,
            "scene: draw each kernel's edge as its photo shows it, or the photo's grey times its mask (default: yes)")
      .text("monolayer", "yes|no", &s.monolayer,
            "scene: kernels in one layer, touching but never drawn over each other, or placed independently and "
            "overlapping where they fall as in the synthetic scene (default: yes)")
      .text("false-singles", "DIR", &s.false_singles_dir,
            "write a PNG crop (6x, outline in red) of every false single with the learned limits into DIR")
      .text("candidates-csv", "FILE", &s.candidates_csv,
            "append one line per corner-free object reaching LWC: lot, frame, truth kernels, rough length and width "
            "(mm), area (px), truth single, overlapping, detected single, limits learned")
      .real("corner-side-max-mm", "V", &s.corner_side_max_mm,
            "length: corner restoration's side lines cover at most this much (KernelMeasureParams; 0: always "
            "6 points)")
      .integer("corner-window", "N", &s.corner_window, "singles: the corner test's window, N x N pixels (odd; 0: by the scale, as ricesingles corner-window's default)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  if (s.kernels.empty()) return options.error("--kernels DIR is required");
  if (s.frames < 1) return options.error("--frames must be at least 1");
  if (s.seed < 0) return options.error("--seed must not be negative");
  if (!(s.pixels_per_mm > 0.0)) return options.error("--pixels-per-mm must be positive");
  if (!s.restore_corners.empty() && s.restore_corners != "yes" && s.restore_corners != "no")
    return options.error("--restore-corners: '" + s.restore_corners + "' is not yes or no");
  if (s.corner_window < 0 || s.corner_window > 99 || (s.corner_window != 0 && s.corner_window % 2 == 0))
    return options.error("--corner-window must be odd, 1 to 99, or 0 (by the scale)");
  if (!(s.corner_side_max_mm >= 0.0 && s.corner_side_max_mm <= 100.0))
    return options.error("--corner-side-max-mm must be in [0, 100]");
  if (!s.photo_rim.empty() && s.photo_rim != "yes" && s.photo_rim != "no")
    return options.error("--photo-rim: '" + s.photo_rim + "' is not yes or no");
  if (!s.monolayer.empty() && s.monolayer != "yes" && s.monolayer != "no")
    return options.error("--monolayer: '" + s.monolayer + "' is not yes or no");
  try {
    auto photos = std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(s.kernels));
    std::vector<Lot> lots;
    const std::vector<std::string> names = s.varieties == "none"
                                               ? std::vector<std::string>{}
                                               : (s.varieties.empty() ? photos->varieties : split_list(s.varieties));
    for (const std::string& v : names) {
      if (std::find(photos->varieties.begin(), photos->varieties.end(), v) == photos->varieties.end())
        return options.error("--varieties: no variety '" + v + "' in " + s.kernels);
      lots.push_back({v, v + ":1"});
    }
    if (!s.blend.empty()) lots.push_back({"blend " + s.blend, s.blend});
    if (lots.empty()) return options.error("nothing to run: --varieties none and no --blend");
    std::printf(
        "## Real-kernel scene: %s (%zu photos, %zu skipped), %g px/mm frames, photos at %g px/mm, coverage "
        "%g, broken fraction %g, %lld frames per lot, seed %lld, sharp corners restored: %s (side lines at most %g "
        "mm), photo rim: %s, monolayer: %s\n\n",
        s.kernels.c_str(), photos->kernels.size(), photos->skipped.size(), s.pixels_per_mm, s.kernels_pixels_per_mm,
        s.coverage, s.broken_fraction, s.frames, s.seed,
        s.restore_corners.empty() ? (rice::SubpixelEdgeParams().restore_corners ? "yes (default)" : "no (default)")
                                  : s.restore_corners.c_str(),
        s.corner_side_max_mm,
        s.photo_rim.empty() ? (rice::sim::RealSceneParams().photo_rim ? "yes (default)" : "no (default)")
                            : s.photo_rim.c_str(),
        s.monolayer.empty() ? (rice::sim::RealSceneParams().monolayer ? "yes (default)" : "no (default)")
                            : s.monolayer.c_str());
    std::vector<LotResult> results;
    for (const Lot& lot : lots) results.push_back(run_lot(s, photos, lot));
    print_singles(results);
    print_length(results);
    print_broken(results);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval real: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
