// rice-eval segment: the contour-extraction experiments of thesis §3.3.3.
// Experiment 3.6 (background quality, Tables 3.6 and 3.7), Experiment 3.7
// (position in a field with illumination fall-off, Table 3.8), its fall-off
// sweep and full field, SMOOTHHYBRIDHIST's sigma, and the time per frame of
// each method (Table 3.9), on scenes rendered with ground truth by
// lib/eval/eval_scenes.h (eval_segment_scenes.h), scored as in
// eval_segment_scoring.h; optionally the images of eval_segment_images.h.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval_segment_images.h"
#include "eval_segment_scenes.h"
#include "eval_segment_scoring.h"
#include "eval_segment_settings.h"
#include "eval/eval_scenes.h"
#include "segment/segmenter.h"
#include "kernel_eval_common.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

using namespace segment_eval;
using rice::SegmentMethod;

// A formation's sub-pixel offset. y is drawn first, in a statement of its own:
// the order of a call's arguments is unspecified (GCC drew the second first,
// clang the first), and the images must not depend on the compiler.
cv::Point2d draw_jitter(std::uniform_real_distribution<double>& unit, std::mt19937_64& rng) {
  const double y = unit(rng);
  return {unit(rng), y};
}

// Thesis Tables 3.7, 3.8 (ME, SEME, MHD) and 3.9 (ms), by method.
struct ThesisRow {
  SegmentMethod method;
  double exp36[3];
  double exp37[3];
  double time_ms;
};
const ThesisRow kThesis[] = {
    {SegmentMethod::naive, {0.007, 0.076, 0.022}, {0.013, 0.111, 0.024}, 1513},
    {SegmentMethod::globalhist, {0.007, 0.072, 0.021}, {0.010, 0.096, 0.019}, 375},
    {SegmentMethod::minerror, {0.064, 0.709, 0.570}, {0.094, 0.892, 0.951}, 407},
    {SegmentMethod::hybridhist, {0.006, 0.065, 0.016}, {0.006, 0.061, 0.011}, 406},
    {SegmentMethod::smoothhybridhist, {0.001, 0.009, 0.001}, {0.002, 0.014, 0.002}, 469},
    {SegmentMethod::localvar, {0.307, 0.371, 0.041}, {0.013, 0.126, 0.039}, 555},
    {SegmentMethod::localvarratio, {0.270, 0.913, 0.949}, {0.091, 0.872, 0.895}, 443},
    {SegmentMethod::log, {0.013, 0.132, 0.059}, {0.015, 0.132, 0.033}, 676},
    {SegmentMethod::canny, {0.027, 0.300, 0.127}, {0.034, 0.334, 0.181}, 1122},
};

// The thesis's row for a method; null for a method the thesis did not test.
const ThesisRow* thesis_row(SegmentMethod method) {
  for (const ThesisRow& row : kThesis)
    if (row.method == method) return &row;
  return nullptr;
}

// "%.3f" of a thesis figure, or "n/a" for a method the thesis did not test.
std::string thesis_figure(const ThesisRow* row, const double ThesisRow::*field, const char* format) {
  if (!row) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, format, row->*field);
  return text;
}

void print_table(const char* title, const std::vector<TableRow>& rows, bool exp36, long observations) {
  const auto& methods = rice::all_segment_methods();
  std::printf("%s\n", title);
  std::printf("%ld grain observations per method; MHD normalised by the largest of the experiment.\n\n", observations);
  std::printf("| method | ME | SEME | MHD | MHD (px) | thesis ME | thesis SEME | thesis MHD |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (size_t m = 0; m < methods.size(); ++m) {
    std::string thesis = "n/a | n/a | n/a";
    if (const ThesisRow* row = thesis_row(methods[m])) {
      const double* t = exp36 ? row->exp36 : row->exp37;
      char text[64];
      std::snprintf(text, sizeof text, "%.3f | %.3f | %.3f", t[0], t[1], t[2]);
      thesis = text;
    }
    std::printf("| %s | %.3f | %.3f | %.3f | %.2f | %s |\n", rice::thesis_name(methods[m]), rows[m].me, rows[m].seme,
                rows[m].mhd, rows[m].mhd_px, thesis.c_str());
  }
  std::printf("\n");
}

void print_me_by_condition(const char* title, const std::vector<MethodScores>& scores,
                           const std::vector<std::string>& conditions) {
  const auto& methods = rice::all_segment_methods();
  std::printf("%s\n\n| method |", title);
  for (const std::string& c : conditions) std::printf(" %s |", c.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < conditions.size(); ++i) std::printf("---:|");
  std::printf("\n");
  for (size_t m = 0; m < methods.size(); ++m) {
    std::printf("| %s |", rice::thesis_name(methods[m]));
    for (size_t c = 0; c < conditions.size(); ++c) {
      std::printf(" %.3f / %.3f |", mean_where(scores[m].me, scores[m].condition, static_cast<int>(c)),
                  mean_where(scores[m].seme, scores[m].condition, static_cast<int>(c)));
    }
    std::printf("\n");
  }
  std::printf("\n");
}

// The ME / SEME / MHD (px) table of every method at each fall-off, then
// whether the default is at most GLOBALHIST at each (MHD in px at the table's
// two decimals; no normalisation across fall-offs).
void print_by_falloff(const std::vector<double>& falloffs, const std::vector<std::vector<TableRow>>& by_falloff) {
  const auto& methods = rice::all_segment_methods();
  std::printf("| method |");
  for (double f : falloffs) std::printf(" F = %.1f |", f);
  std::printf("\n|---|");
  for (size_t f = 0; f < falloffs.size(); ++f) std::printf("---:|");
  std::printf("\n");
  for (size_t m = 0; m < methods.size(); ++m) {
    std::printf("| %s |", rice::thesis_name(methods[m]));
    for (const auto& rows : by_falloff) std::printf(" %.3f / %.3f / %.2f |", rows[m].me, rows[m].seme, rows[m].mhd_px);
    std::printf("\n");
  }
  std::printf("\n");
  const SegmentMethod default_method = rice::SegmentParams{}.method;
  const size_t d = static_cast<size_t>(std::find(methods.begin(), methods.end(), default_method) - methods.begin());
  const size_t g = 1;  // GLOBALHIST
  for (size_t f = 0; f < by_falloff.size(); ++f) {
    const TableRow& a = by_falloff[f][d];
    const TableRow& b = by_falloff[f][g];
    const bool ok = shown(a.me) <= shown(b.me) && shown(a.seme) <= shown(b.seme) &&
                    std::round(a.mhd_px * 100) <= std::round(b.mhd_px * 100);
    std::printf("F = %.1f: %s %s GLOBALHIST on ME, SEME and MHD.\n", falloffs[f], rice::thesis_name(default_method),
                ok ? "is at most" : "is NOT at most");
  }
  std::printf("\n");
}

// Exp. 3.7 on a full field: every frame holds the formation at the twelve
// places of field_centres(), so a global threshold must serve kernels lit
// from full light to 1 - F at once (in Table 3.8 each frame holds one
// formation, and a global threshold sees only its light). Its own random
// streams: the other tables do not change with it.
void run_field(const std::vector<std::vector<cv::Point2d>>& kernels, const SegmentEvalSettings& s,
               bool length_contour) {
  const auto& methods = rice::all_segment_methods();
  const double falloffs[] = {0.0, 0.3, 0.5, 0.7, 0.9};
  const std::vector<cv::Point2d> centres = field_centres();
  std::printf("## Exp. 3.7 on a full field%s\n\n", length_contour ? ", on the contour the length is measured on" : "");
  if (!length_contour) {
    std::printf("One frame holds the formation at %zu places (a 4 x 3 grid, kernels %.0f px apart), so every\n",
                centres.size(), kFieldSpacingPx);
    std::printf("frame has kernels from the centre to the corners, as a chute frame does; a global threshold\n");
    std::printf("must serve all of them at once. Rim %.0f at full light; light 1 - F r^2 on the kernels,\n",
                s.rim_level);
    std::printf("half of that on the plate (grey level 14).\n");
  } else {
    std::printf("The same frames; each object's boundary moved to the grey-level edge as ricelength does%s.\n",
                s.edge.locator == rice::EdgeLocator::area ? "" : " (but with the half-contrast locator)");
  }
  std::printf("ME / SEME / MHD (px) per method, %ld images x %zu kernels at each fall-off.\n\n", s.field_images,
              centres.size() * kernels.size());
  std::mt19937_64 rng(static_cast<uint64_t>(s.seed) * 77 + 13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<TableRow>> by_falloff;
  for (double f : falloffs) {
    std::vector<MethodScores> scores(methods.size());
    for (long i = 0; i < s.field_images; ++i) {
      const cv::Point2d jitter = draw_jitter(unit, rng);
      const rice::EvalSceneSpec spec = position_spec(
          s, f, {}, jitter, static_cast<uint64_t>(s.seed) * 4000037ULL + i * 10007 + static_cast<uint64_t>(f * 100),
          centres, kFieldSpacingPx);
      score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(i), all_method_params(s.smooth_sigma),
                  scores, length_contour, s.edge);
    }
    by_falloff.push_back(summarise(scores));
  }
  print_by_falloff(std::vector<double>(std::begin(falloffs), std::end(falloffs)), by_falloff);
}

// SMOOTHHYBRIDHIST's Gaussian over the tile grid at several widths, against
// GLOBALHIST: the Table 3.8 case (one formation per frame, ten positions, at
// --falloff) and the full field at each fall-off. Own random streams.
void run_sigma_sweep(const std::vector<std::vector<cv::Point2d>>& kernels, const SegmentEvalSettings& s) {
  const double sigmas[] = {0.25, 0.5, 0.75, 1.0, 2.0};
  const double falloffs[] = {0.3, 0.5, 0.7, 0.9};
  std::vector<rice::SegmentParams> configs = {method_params(SegmentMethod::globalhist, s.smooth_sigma)};
  for (double sigma : sigmas) configs.push_back(method_params(SegmentMethod::smoothhybridhist, sigma));
  const auto pos = positions();
  std::printf("## SMOOTHHYBRIDHIST: the Gaussian over the tile grid\n\n");
  std::printf("sigma in tiles (7 x 7 window). One formation per frame: the %zu positions of Table 3.8 at\n",
              pos.size());
  std::printf("fall-off %.2f, %ld image(s) each. Full field: %ld image(s) x %zu kernels per fall-off.\n", s.falloff,
              s.images_per_position, std::max(1L, s.field_images), field_centres().size() * kernels.size());
  std::printf("ME / SEME / MHD (px).\n\n");
  std::mt19937_64 rng(static_cast<uint64_t>(s.seed) * 91 + 29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<TableRow>> columns;
  {
    std::vector<MethodScores> scores(configs.size());
    for (size_t p = 0; p < pos.size(); ++p) {
      for (long i = 0; i < s.images_per_position; ++i) {
        const cv::Point2d jitter = draw_jitter(unit, rng);
        const rice::EvalSceneSpec spec = position_spec(s, s.falloff, pos[p].second, jitter,
                                                       static_cast<uint64_t>(s.seed) * 5000011ULL + p * 10007 + i);
        score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(p), configs, scores);
      }
    }
    columns.push_back(summarise(scores));
  }
  for (double f : falloffs) {
    std::vector<MethodScores> scores(configs.size());
    for (long i = 0; i < std::max(1L, s.field_images); ++i) {
      const cv::Point2d jitter = draw_jitter(unit, rng);
      const rice::EvalSceneSpec spec = position_spec(
          s, f, {}, jitter, static_cast<uint64_t>(s.seed) * 6000013ULL + i * 10007 + static_cast<uint64_t>(f * 100),
          field_centres(), kFieldSpacingPx);
      score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(i), configs, scores);
    }
    columns.push_back(summarise(scores));
  }
  std::printf("| method | Table 3.8 case |");
  for (double f : falloffs) std::printf(" full field, F = %.1f |", f);
  std::printf("\n|---|---:|---:|---:|---:|---:|\n");
  for (size_t c = 0; c < configs.size(); ++c) {
    if (c == 0) {
      std::printf("| GLOBALHIST |");
    } else {
      std::printf("| SMOOTHHYBRIDHIST, sigma %.2f%s |", sigmas[c - 1],
                  sigmas[c - 1] == rice::SmoothHybridHistParams{}.smooth_sigma ? " (default)" : "");
    }
    for (const auto& rows : columns) std::printf(" %.3f / %.3f / %.2f |", rows[c].me, rows[c].seme, rows[c].mhd_px);
    std::printf("\n");
  }
  std::printf("\n");
}

void print_help(const std::vector<rice_eval::EvalOption>& options) {
  std::printf(
      "Usage: rice-eval segment [OPTION...]\n"
      "Thesis §3.3.3: the contour-extraction methods (ricesegment method=) scored by\n"
      "ME (eq. 2.19), SEME (eq. 2.20) and normalised MHD (§2.3) against the truth mask, on\n"
      "a formation of nine kernels rendered with truth (lib/eval/eval_scenes.h):\n"
      "  Experiment 3.6  three background qualities (Table 3.6 levels), Table 3.7\n"
      "  Experiment 3.7  ten positions across a field with illumination fall-off, Table 3.8\n"
      "  Table 3.9       time per 1360x1024 frame of each method with the post filters\n"
      "The thesis's figures are printed beside ours. Each frame goes through the method\n"
      "and the post filters of §3.3.2 (holes filled, dust removed) before scoring.\n");
  rice_eval::print_eval_options(options);
}

// The command line's options, each setting its field of s.
std::vector<rice_eval::EvalOption> segment_options(SegmentEvalSettings& s) {
  using rice_eval::parse_count;
  using rice_eval::parse_number;
  static char sigma_help[160];  // the help names the library's default
  std::snprintf(sigma_help, sizeof sigma_help,
                "SMOOTHHYBRIDHIST's Gaussian over the tile grid, in tiles, for every table (ricesegment "
                "smooth-sigma) [%g]",
                rice::SmoothHybridHistParams{}.smooth_sigma);
  return {
      {"images-per-background", "N", "Exp. 3.6 images of the formation per background [20]",
       [&s](const std::string& v) { s.images_per_background = parse_count("images-per-background", v, 1, 10000); }},
      {"images-per-position", "N", "Exp. 3.7 images per position (10 positions) [2]",
       [&s](const std::string& v) { s.images_per_position = parse_count("images-per-position", v, 1, 10000); }},
      {"falloff", "F", "light fall-off to the corners, 0..1 [0.5]",
       [&s](const std::string& v) { s.falloff = parse_number("falloff", v, 0.0, 1.0); }},
      {"rim-level", "L",
       "Exp. 3.7: grey level of the kernels' rim at full light; the body is 185, so 185 draws kernels without a "
       "rim [235]",
       [&s](const std::string& v) { s.rim_level = parse_number("rim-level", v, 0.0, 255.0); }},
      {"timing-frames", "N", "frames timed per method [10]",
       [&s](const std::string& v) { s.timing_frames = parse_count("timing-frames", v, 1, 10000); }},
      {"no-sweep", nullptr, "skip the Exp. 3.7 fall-off sweep (0.3, 0.5, 0.7, 0.9)",
       [&s](const std::string&) { s.sweep = false; }},
      {"length-contour", nullptr,
       "also score the sweep's and the full field's images on the contour ricelength measures (each boundary "
       "moved to the grey-level edge)",
       [&s](const std::string&) { s.length_contour = true; }},
      {"edge-locator", "NAME", "that edge: area (ricelength's default) or half-contrast [area]",
       [&s](const std::string& v) {
         if (v == "area") {
           s.edge.locator = rice::EdgeLocator::area;
         } else if (v == "half-contrast") {
           s.edge.locator = rice::EdgeLocator::half_contrast;
         } else {
           throw std::invalid_argument("--edge-locator: '" + v + "' is not area or half-contrast");
         }
       }},
      {"field-images", "N",
       "Exp. 3.7 on a full field (the formation at 12 places in one frame): images per fall-off, 0 to skip [2]",
       [&s](const std::string& v) { s.field_images = parse_count("field-images", v, 0, 10000); }},
      {"smooth-sigma", "S", sigma_help,
       [&s](const std::string& v) { s.smooth_sigma = parse_number("smooth-sigma", v, 0.01, 1000.0); }},
      {"sigma-sweep", nullptr,
       "also SMOOTHHYBRIDHIST at sigma 0.25 to 2 against GLOBALHIST, on the Table 3.8 case and the full field",
       [&s](const std::string&) { s.sigma_sweep = true; }},
      {"seed", "S", "kernels, dust and noise [1]",
       [&s](const std::string& v) { s.seed = parse_count("seed", v, 0, 1L << 40); }},
      {"strip", "PATH", "also write a PNG of one kernel's contour per method",
       [&s](const std::string& v) {
         if (v.empty()) throw std::invalid_argument("--strip needs a file name");
         s.strip_path = v;
       }},
      {"field-image", "PATH",
       "also write a PNG of the full field at fall-off 0.9 under GLOBALHIST and SMOOTHHYBRIDHIST",
       [&s](const std::string& v) {
         if (v.empty()) throw std::invalid_argument("--field-image needs a file name");
         s.field_image_path = v;
       }},
  };
}

}  // namespace

int run_segment(int argc, char** argv) {
  SegmentEvalSettings s;
  const std::vector<rice_eval::EvalOption> options = segment_options(s);
  bool help = false;
  if (!rice_eval::parse_eval_options(argc, argv, options, &help, "segment")) return 2;
  if (help) {
    print_help(options);
    return 0;
  }
  const auto& methods = rice::all_segment_methods();
  const std::vector<std::vector<cv::Point2d>> kernels = rice::make_eval_kernels(9, 12.0, static_cast<uint64_t>(s.seed));
  std::mt19937_64 jitter_rng(static_cast<uint64_t>(s.seed) * 31 + 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  std::printf("# rice-eval segment (seed %ld, fall-off %.2f)\n\n", s.seed, s.falloff);
  std::printf("Nine kernels (7 head, 2 broken; 12 px/mm) in a 3x3 formation 120 px apart on a 1360x1024\n");
  std::printf("frame; each image shifts the formation by a random sub-pixel offset and draws new noise.\n\n");

  // ---- Experiment 3.6
  std::vector<MethodScores> exp36(methods.size());
  std::printf("## Experiment 3.6: background quality (Table 3.6)\n\n");
  std::printf("Formation at the centre of the view; the kernel light is scaled to Table 3.6's foreground\n");
  std::printf("means; the clean plate is grey level 3, each dust layer a texture (mean, sd) on it.\n\n");
  std::printf(
      "| background | dust layers (mean, sd) | foreground mean | background mean | ratio | thesis fg | thesis bg | "
      "thesis ratio |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
  const auto bgs = backgrounds();
  std::vector<rice::EvalScene> timing_scenes;
  for (size_t b = 0; b < bgs.size(); ++b) {
    double fg_sum = 0.0, bg_sum = 0.0;
    for (long i = 0; i < s.images_per_background; ++i) {
      rice::EvalSceneSpec spec;
      spec.illumination_falloff = s.falloff;
      spec.background_level = 3.0;
      spec.dust_layers = bgs[b].dust;
      spec.dust_seed = static_cast<uint64_t>(s.seed);  // one plate per background, the same in every image
      spec.foreground_mean = bgs[b].thesis_foreground;
      spec.jitter_px = draw_jitter(unit, jitter_rng);
      spec.noise_seed = static_cast<uint64_t>(s.seed) * 1000003ULL + b * 10007 + static_cast<uint64_t>(i);
      const rice::EvalScene scene = rice::render_eval_scene(kernels, spec);
      fg_sum += scene.foreground_mean;
      bg_sum += scene.background_mean;
      score_scene(scene, static_cast<int>(b), all_method_params(s.smooth_sigma), exp36);
    }
    const double fg = fg_sum / s.images_per_background, bg = bg_sum / s.images_per_background;
    std::string layers;
    for (const rice::DustLayer& l : bgs[b].dust) {
      char text[48];
      std::snprintf(text, sizeof text, "%s(%.0f, %.0f)", layers.empty() ? "" : " + ", l.mean, l.sd);
      layers += text;
    }
    std::printf("| %s | %s | %.1f | %.1f | %.1f | %.0f | %.0f | %.1f |\n", bgs[b].name,
                layers.empty() ? "none" : layers.c_str(), fg, bg, fg / bg, bgs[b].thesis_foreground,
                bgs[b].thesis_background, bgs[b].thesis_ratio);
  }
  std::printf("\n");
  const std::vector<TableRow> rows36 = summarise(exp36);
  print_table("### Table 3.7: contour stability under background variation", rows36, true,
              static_cast<long>(exp36[0].me.size()));
  std::vector<std::string> bg_names;
  for (const Background& b : bgs) bg_names.push_back(b.name);
  print_me_by_condition("ME / SEME by background:", exp36, bg_names);

  // ---- Experiment 3.7
  std::vector<MethodScores> exp37(methods.size());
  const auto pos = positions();
  std::printf("## Experiment 3.7: position across the view\n\n");
  std::printf("Clean plate (grey level 14), kernels 185 with a %.0f rim at full light (%s\n", s.rim_level,
              s.rim_level == 235.0 ? "the simulator's" : "not the simulator's 235:");
  std::printf("levels); light on the kernels falls off as 1 - %.2f r^2 (r = 1 at the corners), on the\n", s.falloff);
  std::printf("background by half of that. %zu positions x %ld images.\n\n", pos.size(), s.images_per_position);
  for (size_t p = 0; p < pos.size(); ++p) {
    for (long i = 0; i < s.images_per_position; ++i) {
      const cv::Point2d jitter = draw_jitter(unit, jitter_rng);
      rice::EvalScene scene = rice::render_eval_scene(
          kernels, position_spec(s, s.falloff, pos[p].second, jitter,
                                 static_cast<uint64_t>(s.seed) * 2000003ULL + p * 10007 + static_cast<uint64_t>(i)));
      score_scene(scene, static_cast<int>(p), all_method_params(s.smooth_sigma), exp37);
      if (static_cast<long>(timing_scenes.size()) < s.timing_frames) timing_scenes.push_back(std::move(scene));
    }
  }
  const std::vector<TableRow> rows37 = summarise(exp37);
  print_table("### Table 3.8: contour stability under position variation", rows37, false,
              static_cast<long>(exp37[0].me.size()));
  std::vector<std::string> pos_names;
  for (int p = 0; p < 3; ++p) pos_names.push_back(pos[p].first);
  print_me_by_condition("ME / SEME at the positions of Table B.2:", exp37, pos_names);

  // ---- Table 3.9
  std::printf("## Table 3.9: time per frame\n\n");
  std::printf("Mean and median wall time of segment_frame + extract_objects on %zu Exp. 3.7 frames\n",
              timing_scenes.size());
  std::printf("(1360x1024), one thread, this machine; the benchmark is build/tests/bench/bench_segment.\n\n");
  std::printf("| method | mean (ms) | median (ms) | thesis (ms) |\n|---|---:|---:|---:|\n");
  for (size_t m = 0; m < methods.size(); ++m) {
    const rice::SegmentParams params = method_params(methods[m], s.smooth_sigma);
    std::vector<double> times;
    cv::Mat binary;
    for (const rice::EvalScene& scene : timing_scenes) {
      const auto start = std::chrono::steady_clock::now();
      rice::segment_frame(scene.image, params, binary);
      const std::vector<rice::SegmentedObject> objects = rice::extract_objects(binary, rice::PostFilterParams{});
      const auto stop = std::chrono::steady_clock::now();
      if (objects.size() > static_cast<size_t>(binary.total())) return 1;  // never: keeps the call from being elided
      times.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    std::printf("| %s | %.2f | %.2f | %s |\n", rice::thesis_name(methods[m]), mean_of(times),
                sorted[sorted.size() / 2], thesis_figure(thesis_row(methods[m]), &ThesisRow::time_ms, "%.0f").c_str());
  }
  std::printf("\n");

  // ---- The default
  const SegmentMethod default_method = rice::SegmentParams{}.method;
  const size_t d = static_cast<size_t>(std::find(methods.begin(), methods.end(), default_method) - methods.begin());
  std::printf("## The default: %s\n\n", rice::thesis_name(default_method));
  const size_t g = 1;  // GLOBALHIST
  std::printf("Comparisons at the tables' precision (3 decimals).\n\n");
  const bool not_worse = at_most_on_all_three(rows37[d], rows37[g]);
  std::printf(
      "Exp. 3.7 (fall-off %.2f): %s ME, SEME and MHD %s those of GLOBALHIST (%.3f %.3f %.3f vs %.3f %.3f %.3f).\n",
      s.falloff, rice::thesis_name(default_method), not_worse ? "are at most" : "are NOT all at most", rows37[d].me,
      rows37[d].seme, rows37[d].mhd, rows37[g].me, rows37[g].seme, rows37[g].mhd);
  // A method replaces the default only if it is lower on all three metrics in both experiments.
  bool any_beats = false;
  for (size_t m = 0; m < methods.size(); ++m) {
    if (m == d) continue;
    bool beats_in[2];
    for (int e = 0; e < 2; ++e) {
      const std::vector<TableRow>& r = e == 0 ? rows36 : rows37;
      beats_in[e] = lower_on_all_three(r[m], r[d]);
      if (beats_in[e]) {
        std::printf("%s is lower than %s on all three metrics in Exp. %s.\n", rice::thesis_name(methods[m]),
                    rice::thesis_name(default_method), e == 0 ? "3.6" : "3.7");
      }
    }
    if (beats_in[0] && beats_in[1]) {
      std::printf("%s beats %s in both experiments: it should be the default.\n", rice::thesis_name(methods[m]),
                  rice::thesis_name(default_method));
      any_beats = true;
    }
  }
  if (!any_beats) {
    std::printf("No method is lower than %s on all three metrics in both experiments: it stays the default.\n",
                rice::thesis_name(default_method));
  }
  std::printf("\n");

  // The fall-off sweep, on the methods' binaries or on the contour ricelength
  // measures (the same images: each run starts from the same jitter state).
  const auto run_sweep = [&](std::mt19937_64& rng, bool length_contour) {
    const double falloffs[] = {0.3, 0.5, 0.7, 0.9};
    if (length_contour) {
      std::printf("## Exp. 3.7 against the fall-off, on the contour the length is measured on\n\n");
      std::printf("The images of the fall-off sweep; each object's boundary moved to the grey-level edge as\n");
      std::printf("ricelength does (boundary=subpixel%s), scored as the pixels whose centre it encloses.\n",
                  s.edge.locator == rice::EdgeLocator::area ? "" : ", but with the half-contrast locator");
      std::printf("ME / SEME / MHD (px) per method, 10 positions x 1 image at each fall-off 1 - F r^2.\n\n");
    } else {
      std::printf("## Exp. 3.7 against the fall-off\n\n");
      std::printf("ME / SEME / MHD (px) per method, 10 positions x 1 image at each fall-off 1 - F r^2.\n\n");
    }
    std::vector<std::vector<TableRow>> by_falloff;
    for (double f : falloffs) {
      std::vector<MethodScores> scores(methods.size());
      for (size_t p = 0; p < pos.size(); ++p) {
        const cv::Point2d jitter = draw_jitter(unit, rng);
        const rice::EvalSceneSpec spec =
            position_spec(s, f, pos[p].second, jitter,
                          static_cast<uint64_t>(s.seed) * 3000017ULL + p * 10007 + static_cast<uint64_t>(f * 100));
        score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(p), all_method_params(s.smooth_sigma),
                    scores, length_contour, s.edge);
      }
      by_falloff.push_back(summarise(scores));
    }
    print_by_falloff(std::vector<double>(std::begin(falloffs), std::end(falloffs)), by_falloff);
  };
  const std::mt19937_64 sweep_start = jitter_rng;
  if (s.sweep) run_sweep(jitter_rng, false);
  if (s.length_contour) {
    std::mt19937_64 rng = sweep_start;
    run_sweep(rng, true);
  }

  if (s.sigma_sweep) run_sigma_sweep(kernels, s);
  if (s.field_images > 0) {
    run_field(kernels, s, false);
    if (s.length_contour) run_field(kernels, s, true);
  }

  if (!s.field_image_path.empty() && write_field_image(s.field_image_path, kernels, s) != 0) return 1;
  if (!s.strip_path.empty()) return write_strip(s.strip_path, kernels, s);
  return 0;
}

}  // namespace rice_eval
