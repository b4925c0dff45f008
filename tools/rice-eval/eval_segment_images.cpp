#include "eval_segment_images.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "eval_segment_scenes.h"
#include "eval_segment_scoring.h"
#include "segment/segmenter.h"

namespace rice_eval::segment_eval {

using rice::SegmentMethod;

namespace {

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

// Writes image to path; says so (0) or why not (1).
int write_png(const std::string& path, const cv::Mat& image, const char* what) {
  if (!cv::imwrite(path, image)) {
    std::fprintf(stderr, "rice-eval segment: could not write the %s to '%s'\n", what, path.c_str());
    return 1;
  }
  std::printf("Wrote the %s (%dx%d) to %s\n\n", what, image.cols, image.rows, path.c_str());
  return 0;
}

}  // namespace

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
    const rice::EvalSceneSpec spec =
        position_spec(s, s.falloff, pos[p].second, {0.0, 0.0}, static_cast<uint64_t>(s.seed) * 100 + 8);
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
  return write_png(path, strip, "contour strip");
}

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
  return write_png(path, image, "full-field image");
}

}  // namespace rice_eval::segment_eval
