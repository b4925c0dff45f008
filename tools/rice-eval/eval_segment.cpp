// rice-eval segment: the contour-extraction experiments of thesis §3.3.3.
// Experiment 3.6 (background quality, Tables 3.6 and 3.7), Experiment 3.7
// (position in a field with illumination fall-off, Table 3.8) and the time
// per frame of each method (Table 3.9), on scenes rendered with ground truth
// by lib/segment/eval_scenes.h; optionally an image strip of one kernel's
// contour under every method (Appendix B).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "length/subpixel_edge.h"
#include "segment/eval_scenes.h"
#include "segment/post_filters.h"
#include "segment/segmentation_metrics.h"
#include "segment/segmenter.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

using rice::SegmentMethod;

struct SegmentEvalSettings {
  long images_per_background = 20;  // Exp. 3.6: 20 images of each grain
  long images_per_position = 2;     // Exp. 3.7: 10 positions (thesis: 10 images of each grain)
  double falloff = 0.5;             // illumination fall-off to the corners, both experiments
  double rim_level = 235.0;         // Exp. 3.7: the kernels' rim at full light (185, the body: no rim)
  long timing_frames = 10;
  bool sweep = true;            // Exp. 3.7 at several fall-offs
  bool length_contour = false;  // also score the sub-pixel contour ricelength measures
  long field_images = 2;        // Exp. 3.7 on a full field: images per fall-off (0: skip)
  double smooth_sigma = rice::SmoothHybridHistParams{}.smooth_sigma;  // SMOOTHHYBRIDHIST, in tiles
  bool sigma_sweep = false;  // SMOOTHHYBRIDHIST at several sigmas against GLOBALHIST
  long seed = 1;
  std::string strip_path;        // empty: no strip
  std::string field_image_path;  // empty: no full-field image
};

// Table 3.6: the thesis's foreground and background means.
struct Background {
  const char* name;
  double thesis_foreground;
  double thesis_background;
  double thesis_ratio;
  std::vector<rice::DustLayer> dust;
};

// Dust layers: the means make the background means of Table 3.6 (3, 17, 24
// grey levels); the thesis gives no spread, ours is about 40 % of the mean,
// correlated over 2 px (eval_scenes.h).
std::vector<Background> backgrounds() {
  return {{"Teflon flat", 112, 3, 33.7, {}},
          {"Teflon 1x dust", 117, 17, 6.9, {{14.0, 6.0}}},
          {"Teflon 2x dust", 119, 24, 4.9, {{14.0, 6.0}, {7.0, 3.0}}}};
}

// Formation centres of Exp. 3.7: the 3x3 formation (240 px across plus a
// kernel) moved over the field, from the centre to the far right and the corners.
std::vector<std::pair<const char*, cv::Point2d>> positions() {
  return {{"centre", {680, 512}},        {"centre right", {920, 512}}, {"far right", {1170, 512}},
          {"centre left", {440, 512}},   {"far left", {190, 512}},     {"top centre", {680, 190}},
          {"bottom centre", {680, 834}}, {"top right", {1170, 190}},   {"bottom left", {190, 834}},
          {"bottom right", {1170, 834}}};
}

// Thesis Tables 3.7, 3.8 (ME, SEME, MHD) and 3.9 (ms), in all_segment_methods() order.
struct ThesisRow {
  double exp36[3];
  double exp37[3];
  double time_ms;
};
const ThesisRow kThesis[] = {
    {{0.007, 0.076, 0.022}, {0.013, 0.111, 0.024}, 1513},  // NAIVETHRESH
    {{0.007, 0.072, 0.021}, {0.010, 0.096, 0.019}, 375},   // GLOBALHIST
    {{0.064, 0.709, 0.570}, {0.094, 0.892, 0.951}, 407},   // MINERRORTHRESH
    {{0.006, 0.065, 0.016}, {0.006, 0.061, 0.011}, 406},   // HYBRIDHIST
    {{0.001, 0.009, 0.001}, {0.002, 0.014, 0.002}, 469},   // SMOOTHHYBRIDHIST
    {{0.307, 0.371, 0.041}, {0.013, 0.126, 0.039}, 555},   // LOCALVAR
    {{0.270, 0.913, 0.949}, {0.091, 0.872, 0.895}, 443},   // LOCALVARRATIO
    {{0.013, 0.132, 0.059}, {0.015, 0.132, 0.033}, 676},   // EDGELOG
    {{0.027, 0.300, 0.127}, {0.034, 0.334, 0.181}, 1122},  // EDGECANNY
};

// One frame through a method and the post filters of §3.3.2: holes filled,
// 8-connected objects, dust removed; what is left, drawn filled, is what the
// later stages see. Also returns the objects (for the strip).
cv::Mat filtered_binary(const cv::Mat& image, const rice::SegmentParams& params,
                        std::vector<rice::SegmentedObject>* kept) {
  cv::Mat binary;
  rice::segment_frame(image, params, binary);
  std::vector<rice::SegmentedObject> objects = rice::extract_objects(binary, rice::PostFilterParams{});
  cv::Mat filtered = cv::Mat::zeros(image.size(), CV_8UC1);
  std::vector<rice::Contour> contours;
  for (rice::SegmentedObject& o : objects) {
    if (o.flag == rice::SegmentFlag::dust) continue;
    contours.push_back(o.contour);
    if (kept) kept->push_back(std::move(o));
  }
  cv::drawContours(filtered, contours, -1, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  return filtered;
}

// The contour ricelength measures by default: each object's boundary moved to
// the grey-level edge (refine_boundary_to_edge, default parameters), drawn as
// a mask of the pixels whose centre lies inside it, so that the metrics score
// it like a binary.
cv::Mat length_contour_binary(const cv::Mat& image, const rice::SegmentParams& params) {
  std::vector<rice::SegmentedObject> objects;
  filtered_binary(image, params, &objects);
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8UC1);
  std::vector<std::vector<double>> crossings(static_cast<size_t>(image.rows));  // per row, where edges cross it
  for (const rice::SegmentedObject& o : objects) {
    if (o.contour.size() < 3) continue;
    const std::vector<cv::Point2d> edge = rice::refine_boundary_to_edge(image, o.contour);
    // Scanlines through the pixel centres: each polygon edge crosses rows
    // min(y) <= r < max(y) (half-open, so a vertex on a row counts once).
    int first_row = image.rows, last_row = -1;
    for (size_t i = 0; i < edge.size(); ++i) {
      const cv::Point2d a = edge[i], b = edge[(i + 1) % edge.size()];
      if (a.y == b.y) continue;
      const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
      const int r0 = std::max(0, static_cast<int>(std::ceil(lo)));
      const int r1 = std::min(image.rows - 1, static_cast<int>(std::ceil(hi)) - 1);
      for (int r = r0; r <= r1; ++r) {
        crossings[static_cast<size_t>(r)].push_back(a.x + (r - a.y) * (b.x - a.x) / (b.y - a.y));
        first_row = std::min(first_row, r), last_row = std::max(last_row, r);
      }
    }
    for (int r = first_row; r <= last_row; ++r) {
      std::vector<double>& xs = crossings[static_cast<size_t>(r)];
      std::sort(xs.begin(), xs.end());
      uint8_t* row = mask.ptr<uint8_t>(r);
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {  // even-odd: inside between pairs of crossings
        const int c0 = std::max(0, static_cast<int>(std::ceil(xs[k])));
        const int c1 = std::min(image.cols, static_cast<int>(std::ceil(xs[k + 1])));
        for (int c = c0; c < c1; ++c) row[c] = 255;
      }
      xs.clear();
    }
  }
  return mask;
}

// Scores of every grain observation of one experiment, per method.
struct MethodScores {
  std::vector<double> me, seme, mhd_px;
  std::vector<int> condition;  // index of the background or position of each observation
};

// One configuration per table row: ricesegment's defaults with the method
// set, and SMOOTHHYBRIDHIST's sigma over the tile grid as given.
rice::SegmentParams method_params(SegmentMethod method, double smooth_sigma) {
  rice::SegmentParams params;
  params.method = method;
  params.tiles.smooth_sigma = smooth_sigma;
  return params;
}

std::vector<rice::SegmentParams> all_method_params(double smooth_sigma) {
  std::vector<rice::SegmentParams> configs;
  for (SegmentMethod m : rice::all_segment_methods()) configs.push_back(method_params(m, smooth_sigma));
  return configs;
}

void score_scene(const rice::EvalScene& scene, int condition, const std::vector<rice::SegmentParams>& configs,
                 std::vector<MethodScores>& scores, bool length_contour = false) {
  for (size_t m = 0; m < configs.size(); ++m) {
    const cv::Mat filtered = length_contour ? length_contour_binary(scene.image, configs[m])
                                            : filtered_binary(scene.image, configs[m], nullptr);
    for (const cv::Rect& roi : scene.kernel_rois) {
      const rice::SegmentationScores s = rice::score_segmentation(filtered, scene.truth_mask, roi);
      scores[m].me.push_back(s.misclassification);
      scores[m].seme.push_back(s.edge_mismatch);
      scores[m].mhd_px.push_back(s.hausdorff_px);
      scores[m].condition.push_back(condition);
    }
  }
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / v.size();
}

double mean_where(const std::vector<double>& v, const std::vector<int>& condition, int which) {
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    if (condition[i] != which) continue;
    sum += v[i];
    ++n;
  }
  return n ? sum / n : 0.0;
}

struct TableRow {
  double me, seme, mhd, mhd_px;
};

// Comparisons at the tables' precision (3 decimals): a difference the table
// cannot show is not a win.
double shown(double v) { return std::round(v * 1000.0) / 1000.0; }
bool lower_on_all_three(const TableRow& a, const TableRow& b) {
  return shown(a.me) < shown(b.me) && shown(a.seme) < shown(b.seme) && shown(a.mhd) < shown(b.mhd);
}
bool at_most_on_all_three(const TableRow& a, const TableRow& b) {
  return shown(a.me) <= shown(b.me) && shown(a.seme) <= shown(b.seme) && shown(a.mhd) <= shown(b.mhd);
}

// Means per method; MHD normalised by the largest MHD of any grain
// observation of any method in the experiment (§2.3).
std::vector<TableRow> summarise(const std::vector<MethodScores>& scores) {
  double max_mhd = 0.0;
  for (const MethodScores& s : scores) {
    for (double v : s.mhd_px) max_mhd = std::max(max_mhd, v);
  }
  std::vector<TableRow> rows;
  for (const MethodScores& s : scores) {
    rows.push_back(
        {mean_of(s.me), mean_of(s.seme), max_mhd > 0 ? mean_of(s.mhd_px) / max_mhd : 0.0, mean_of(s.mhd_px)});
  }
  return rows;
}

void print_table(const char* title, const std::vector<TableRow>& rows, bool exp36, long observations) {
  const auto& methods = rice::all_segment_methods();
  std::printf("%s\n", title);
  std::printf("%ld grain observations per method; MHD normalised by the largest of the experiment.\n\n", observations);
  std::printf("| method | ME | SEME | MHD | MHD (px) | thesis ME | thesis SEME | thesis MHD |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (size_t m = 0; m < methods.size(); ++m) {
    const double* t = exp36 ? kThesis[m].exp36 : kThesis[m].exp37;
    std::printf("| %s | %.3f | %.3f | %.3f | %.2f | %.3f | %.3f | %.3f |\n", rice::thesis_name(methods[m]), rows[m].me,
                rows[m].seme, rows[m].mhd, rows[m].mhd_px, t[0], t[1], t[2]);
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

// Crop of one kernel with the contour of the object covering its centre
// drawn in green, scaled up 3x, for the strip.
cv::Mat contour_thumbnail(const rice::EvalScene& scene, size_t kernel, const rice::SegmentParams& params) {
  std::vector<rice::SegmentedObject> objects;
  filtered_binary(scene.image, params, &objects);
  const cv::Rect roi = scene.kernel_rois[kernel];
  cv::Mat colour;
  cv::cvtColor(scene.image(roi), colour, cv::COLOR_GRAY2BGR);
  constexpr int kScale = 3;
  cv::resize(colour, colour, roi.size() * kScale, 0, 0, cv::INTER_NEAREST);
  for (const rice::SegmentedObject& o : objects) {
    if (!(o.bbox & roi).area()) continue;
    std::vector<cv::Point> scaled;
    for (const cv::Point& p : o.contour) {
      const cv::Point q = p - roi.tl();
      if (q.x < -1 || q.y < -1 || q.x > roi.width || q.y > roi.height) continue;
      scaled.emplace_back(q.x * kScale + kScale / 2, q.y * kScale + kScale / 2);
    }
    for (const cv::Point& p : scaled) cv::circle(colour, p, 1, cv::Scalar(0, 255, 0), cv::FILLED);
  }
  return colour;
}

cv::Mat labelled(const cv::Mat& image, const std::string& text, cv::Size cell) {
  cv::Mat out(cell, CV_8UC3, cv::Scalar(40, 40, 40));
  const cv::Rect at((cell.width - image.cols) / 2, 18 + (cell.height - 18 - image.rows) / 2, image.cols, image.rows);
  if (!image.empty()) image.copyTo(out(at & cv::Rect(0, 0, cell.width, cell.height)));
  cv::putText(out, text, cv::Point(4, 13), cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  return out;
}

int write_strip(const std::string& path, const std::vector<std::vector<cv::Point2d>>& kernels,
                const SegmentEvalSettings& s) {
  // Columns: the three backgrounds of Exp. 3.6 and three positions of Exp. 3.7 (Tables B.1, B.2).
  std::vector<std::pair<std::string, rice::EvalScene>> columns;
  for (const Background& b : backgrounds()) {
    rice::EvalSceneSpec spec;
    spec.illumination_falloff = s.falloff;
    spec.background_level = 3.0;
    spec.dust_layers = b.dust;
    spec.dust_seed = static_cast<uint64_t>(s.seed);
    spec.foreground_mean = b.thesis_foreground;
    spec.noise_seed = static_cast<uint64_t>(s.seed) * 100 + 7;
    columns.emplace_back(b.name, rice::render_eval_scene(kernels, spec));
  }
  const auto pos = positions();
  for (int p = 0; p < 3; ++p) {
    rice::EvalSceneSpec spec;
    spec.illumination_falloff = s.falloff;
    spec.formation_centre = pos[p].second;
    spec.noise_seed = static_cast<uint64_t>(s.seed) * 100 + 8;
    columns.emplace_back(pos[p].first, rice::render_eval_scene(kernels, spec));
  }
  // The kernel in the formation's right column, middle row: the farthest right, where the light falls off.
  const size_t kernel = 5;
  std::vector<std::vector<cv::Mat>> cells;
  cv::Size thumb(0, 0);
  for (SegmentMethod m : rice::all_segment_methods()) {
    std::vector<cv::Mat> row;
    for (auto& column : columns) {
      row.push_back(contour_thumbnail(column.second, kernel, method_params(m, s.smooth_sigma)));
      thumb.width = std::max(thumb.width, row.back().cols);
      thumb.height = std::max(thumb.height, row.back().rows);
    }
    cells.push_back(row);
  }
  const cv::Size cell(thumb.width + 8, thumb.height + 24);
  std::vector<cv::Mat> rows;
  {
    std::vector<cv::Mat> header{labelled(cv::Mat(), "method", cv::Size(150, 24))};
    for (auto& column : columns) header.push_back(labelled(cv::Mat(), column.first, cv::Size(cell.width, 24)));
    cv::Mat h;
    cv::hconcat(header, h);
    rows.push_back(h);
  }
  const auto& methods = rice::all_segment_methods();
  for (size_t m = 0; m < methods.size(); ++m) {
    std::vector<cv::Mat> row{labelled(cv::Mat(), rice::thesis_name(methods[m]), cv::Size(150, cell.height))};
    for (const cv::Mat& c : cells[m]) row.push_back(labelled(c, "", cell));
    cv::Mat r;
    cv::hconcat(row, r);
    rows.push_back(r);
  }
  cv::Mat strip;
  cv::vconcat(rows, strip);
  if (!cv::imwrite(path, strip)) {
    std::fprintf(stderr, "rice-eval segment: could not write the strip to '%s'\n", path.c_str());
    return 1;
  }
  std::printf("Wrote the contour strip (%dx%d) to %s\n\n", strip.cols, strip.rows, path.c_str());
  return 0;
}

// An Exp. 3.7 scene: the clean plate, the settings' rim, the given fall-off,
// the formation about centre (or about each of centres when not empty).
rice::EvalSceneSpec position_spec(const SegmentEvalSettings& s, double falloff, cv::Point2d centre, cv::Point2d jitter,
                                  uint64_t noise_seed, const std::vector<cv::Point2d>& centres = {},
                                  double spacing_px = 120.0) {
  rice::EvalSceneSpec spec;
  spec.illumination_falloff = falloff;
  spec.formation_centre = centre;
  spec.formation_centres = centres;
  spec.spacing_px = spacing_px;
  spec.rim_level = s.rim_level;
  spec.jitter_px = jitter;
  spec.noise_seed = noise_seed;
  return spec;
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

// Formation centres of the full field: a 4 x 3 grid over the 1360 x 1024
// frame, the formation's kernels 110 px apart, so that one frame holds
// kernels from the centre to the corners as a chute frame does.
std::vector<cv::Point2d> field_centres() {
  std::vector<cv::Point2d> centres;
  for (double y : {166.0, 512.0, 858.0}) {
    for (double x : {166.0, 509.0, 851.0, 1194.0}) centres.emplace_back(x, y);
  }
  return centres;
}
constexpr double kFieldSpacingPx = 110.0;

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
    std::printf("The same frames; each object's boundary moved to the grey-level edge as ricelength does.\n");
  }
  std::printf("ME / SEME / MHD (px) per method, %ld images x %zu kernels at each fall-off.\n\n", s.field_images,
              centres.size() * kernels.size());
  std::mt19937_64 rng(static_cast<uint64_t>(s.seed) * 77 + 13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<TableRow>> by_falloff;
  for (double f : falloffs) {
    std::vector<MethodScores> scores(methods.size());
    for (long i = 0; i < s.field_images; ++i) {
      const cv::Point2d jitter(unit(rng), unit(rng));
      const rice::EvalSceneSpec spec = position_spec(
          s, f, {}, jitter, static_cast<uint64_t>(s.seed) * 4000037ULL + i * 10007 + static_cast<uint64_t>(f * 100),
          centres, kFieldSpacingPx);
      score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(i), all_method_params(s.smooth_sigma),
                  scores, length_contour);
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
        const cv::Point2d jitter(unit(rng), unit(rng));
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
      const cv::Point2d jitter(unit(rng), unit(rng));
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

// The full field at fall-off 0.9 under GLOBALHIST and SMOOTHHYBRIDHIST, side
// by side at half size: each method's objects (after the post filters)
// outlined in green on the frame, shown with a square-root display curve so
// that the dim corners can be seen (the methods see the frame as rendered).
int write_field_image(const std::string& path, const std::vector<std::vector<cv::Point2d>>& kernels,
                      const SegmentEvalSettings& s) {
  constexpr double kFalloff = 0.9;
  const rice::EvalScene scene = rice::render_eval_scene(
      kernels, position_spec(s, kFalloff, {}, {0.0, 0.0}, static_cast<uint64_t>(s.seed) * 100 + 9, field_centres(),
                             kFieldSpacingPx));
  cv::Mat lut(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) lut.at<uint8_t>(v) = cv::saturate_cast<uint8_t>(255.0 * std::sqrt(v / 255.0));
  cv::Mat shown;
  cv::LUT(scene.image, lut, shown);
  std::vector<cv::Mat> panels;
  for (SegmentMethod m : {SegmentMethod::globalhist, SegmentMethod::smoothhybridhist}) {
    std::vector<rice::SegmentedObject> objects;
    filtered_binary(scene.image, method_params(m, s.smooth_sigma), &objects);
    cv::Mat colour;
    cv::cvtColor(shown, colour, cv::COLOR_GRAY2BGR);
    std::vector<std::vector<cv::Point>> contours;
    for (const rice::SegmentedObject& o : objects) contours.emplace_back(o.contour.begin(), o.contour.end());
    cv::drawContours(colour, contours, -1, cv::Scalar(0, 255, 0), 2, cv::LINE_8);
    cv::resize(colour, colour, colour.size() / 2, 0, 0, cv::INTER_AREA);
    char title[96];
    std::snprintf(title, sizeof title, "%s: %zu objects (%zu kernels drawn), fall-off %.1f", rice::thesis_name(m),
                  objects.size(), scene.kernel_rois.size(), kFalloff);
    panels.push_back(labelled(colour, title, cv::Size(colour.cols + 8, colour.rows + 24)));
  }
  cv::Mat image;
  cv::hconcat(panels, image);
  if (!cv::imwrite(path, image)) {
    std::fprintf(stderr, "rice-eval segment: could not write the field image to '%s'\n", path.c_str());
    return 1;
  }
  std::printf("Wrote the full-field image (%dx%d) to %s\n\n", image.cols, image.rows, path.c_str());
  return 0;
}

void print_help() {
  std::printf(
      "Usage: rice-eval segment [OPTION...]\n"
      "Thesis §3.3.3: the nine contour-extraction methods (ricesegment method=) scored by\n"
      "ME (eq. 2.19), SEME (eq. 2.20) and normalised MHD (§2.3) against the truth mask, on\n"
      "a formation of nine kernels rendered with truth (lib/segment/eval_scenes.h):\n"
      "  Experiment 3.6  three background qualities (Table 3.6 levels), Table 3.7\n"
      "  Experiment 3.7  ten positions across a field with illumination fall-off, Table 3.8\n"
      "  Table 3.9       time per 1360x1024 frame of each method with the post filters\n"
      "The thesis's figures are printed beside ours. Each frame goes through the method\n"
      "and the post filters of §3.3.2 (holes filled, dust removed) before scoring.\n\n"
      "Options:\n"
      "  --images-per-background N  Exp. 3.6 images of the formation per background [20]\n"
      "  --images-per-position N    Exp. 3.7 images per position (10 positions) [2]\n"
      "  --falloff F                light fall-off to the corners, 0..1 [0.5]\n"
      "  --rim-level L              Exp. 3.7: grey level of the kernels' rim at full light; the\n"
      "                             body is 185, so 185 draws kernels without a rim [235]\n"
      "  --timing-frames N          frames timed per method [10]\n"
      "  --no-sweep                 skip the Exp. 3.7 fall-off sweep (0.3, 0.5, 0.7, 0.9)\n"
      "  --length-contour           also score the sweep's and the full field's images on the contour\n"
      "                             ricelength measures (each boundary moved to the grey-level edge)\n"
      "  --field-images N           Exp. 3.7 on a full field (the formation at 12 places in one\n"
      "                             frame): images per fall-off, 0 to skip [2]\n"
      "  --smooth-sigma S           SMOOTHHYBRIDHIST's Gaussian over the tile grid, in tiles, for\n"
      "                             every table (ricesegment smooth-sigma) [%g]\n"
      "  --sigma-sweep              also SMOOTHHYBRIDHIST at sigma 0.25 to 2 against GLOBALHIST, on\n"
      "                             the Table 3.8 case and the full field\n"
      "  --seed S                   kernels, dust and noise [1]\n"
      "  --strip PATH               also write a PNG of one kernel's contour per method\n"
      "  --field-image PATH         also write a PNG of the full field at fall-off 0.9 under\n"
      "                             GLOBALHIST and SMOOTHHYBRIDHIST\n"
      "  --help                     this text\n",
      rice::SmoothHybridHistParams{}.smooth_sigma);
}

long parse_long(const std::string& name, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi) {
    throw std::invalid_argument("--" + name + ": '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return v;
}

double parse_double(const std::string& name, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument("--" + name + ": '" + text + "' is not a number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return v;
}

// Returns false after printing the error; sets *help for --help.
bool parse_args(int argc, char** argv, SegmentEvalSettings& s, bool* help) {
  *help = false;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        *help = true;
        return true;
      }
      if (arg.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + arg + "'");
      if (arg == "--no-sweep") {
        s.sweep = false;
        continue;
      }
      if (arg == "--length-contour") {
        s.length_contour = true;
        continue;
      }
      if (arg == "--sigma-sweep") {
        s.sigma_sweep = true;
        continue;
      }
      std::string name = arg.substr(2);
      std::string value;
      const size_t eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else {
        if (i + 1 >= argc) throw std::invalid_argument("--" + name + " needs a value");
        value = argv[++i];
      }
      if (name == "images-per-background") {
        s.images_per_background = parse_long(name, value, 1, 10000);
      } else if (name == "images-per-position") {
        s.images_per_position = parse_long(name, value, 1, 10000);
      } else if (name == "smooth-sigma") {
        s.smooth_sigma = parse_double(name, value, 0.01, 1000.0);
      } else if (name == "field-images") {
        s.field_images = parse_long(name, value, 0, 10000);
      } else if (name == "falloff") {
        s.falloff = parse_double(name, value, 0.0, 1.0);
      } else if (name == "rim-level") {
        s.rim_level = parse_double(name, value, 0.0, 255.0);
      } else if (name == "timing-frames") {
        s.timing_frames = parse_long(name, value, 1, 10000);
      } else if (name == "seed") {
        s.seed = parse_long(name, value, 0, 1L << 40);
      } else if (name == "strip") {
        if (value.empty()) throw std::invalid_argument("--strip needs a file name");
        s.strip_path = value;
      } else if (name == "field-image") {
        if (value.empty()) throw std::invalid_argument("--field-image needs a file name");
        s.field_image_path = value;
      } else {
        throw std::invalid_argument("unknown option '--" + name + "' (see rice-eval segment --help)");
      }
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rice-eval segment: %s\n", e.what());
    return false;
  }
  return true;
}

}  // namespace

int run_segment(int argc, char** argv) {
  SegmentEvalSettings s;
  bool help = false;
  if (!parse_args(argc, argv, s, &help)) return 2;
  if (help) {
    print_help();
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
      spec.jitter_px = cv::Point2d(unit(jitter_rng), unit(jitter_rng));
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
      const cv::Point2d jitter(unit(jitter_rng), unit(jitter_rng));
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
    std::printf("| %s | %.2f | %.2f | %.0f |\n", rice::thesis_name(methods[m]), mean_of(times),
                sorted[sorted.size() / 2], kThesis[m].time_ms);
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
      std::printf("ricelength does (boundary=subpixel), scored as the pixels whose centre it encloses.\n");
      std::printf("ME / SEME / MHD (px) per method, 10 positions x 1 image at each fall-off 1 - F r^2.\n\n");
    } else {
      std::printf("## Exp. 3.7 against the fall-off\n\n");
      std::printf("ME / SEME / MHD (px) per method, 10 positions x 1 image at each fall-off 1 - F r^2.\n\n");
    }
    std::vector<std::vector<TableRow>> by_falloff;
    for (double f : falloffs) {
      std::vector<MethodScores> scores(methods.size());
      for (size_t p = 0; p < pos.size(); ++p) {
        const cv::Point2d jitter(unit(rng), unit(rng));
        const rice::EvalSceneSpec spec =
            position_spec(s, f, pos[p].second, jitter,
                          static_cast<uint64_t>(s.seed) * 3000017ULL + p * 10007 + static_cast<uint64_t>(f * 100));
        score_scene(rice::render_eval_scene(kernels, spec), static_cast<int>(p), all_method_params(s.smooth_sigma),
                    scores, length_contour);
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
