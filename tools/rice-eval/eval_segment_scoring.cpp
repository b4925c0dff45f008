#include "eval_segment_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "length/subpixel_edge.h"
#include "eval/segmentation_metrics.h"

namespace rice_eval::segment_eval {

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

cv::Mat length_contour_binary(const cv::Mat& image, const rice::SegmentParams& params,
                              const rice::SubpixelEdgeParams& edge_params) {
  std::vector<rice::SegmentedObject> objects;
  filtered_binary(image, params, &objects);
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8UC1);
  std::vector<std::vector<double>> crossings(static_cast<size_t>(image.rows));  // per row, where edges cross it
  for (const rice::SegmentedObject& o : objects) {
    if (o.contour.size() < 3) continue;
    const std::vector<cv::Point2d> edge = rice::refine_boundary_to_edge(image, o.contour, edge_params);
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

// One configuration per table row: ricesegment's defaults with the method
// set, and SMOOTHHYBRIDHIST's sigma over the tile grid as given.
rice::SegmentParams method_params(rice::SegmentMethod method, double smooth_sigma) {
  rice::SegmentParams params;
  params.method = method;
  params.tiles.smooth_sigma = smooth_sigma;
  return params;
}

std::vector<rice::SegmentParams> all_method_params(double smooth_sigma) {
  std::vector<rice::SegmentParams> configs;
  for (rice::SegmentMethod m : rice::all_segment_methods()) configs.push_back(method_params(m, smooth_sigma));
  return configs;
}

void score_scene(const rice::EvalScene& scene, int condition, const std::vector<rice::SegmentParams>& configs,
                 std::vector<MethodScores>& scores, bool length_contour, const rice::SubpixelEdgeParams& edge) {
  for (size_t m = 0; m < configs.size(); ++m) {
    const cv::Mat filtered = length_contour ? length_contour_binary(scene.image, configs[m], edge)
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

}  // namespace rice_eval::segment_eval
