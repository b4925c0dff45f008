// rice-eval photo-edges: the default length measure on the kernel photos
// themselves, without the real-kernel scene: each photo area-averaged down to
// a frame scale (what an ideal camera at that scale would record of it),
// segmented at half contrast, its boundary refined as ricelength does, and
// its Feret length compared with the photo's truth (definitions A and B,
// docs/real-kernels.md). Controls: the half-contrast edge locator, and the
// photo's mask drawn in one grey (no rim). Separates what the scene's
// rendering does to the length from what the edge locator does on real rims.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../common/cli.h"
#include "length/kernel_measure.h"
#include "length/subpixel_edge.h"
#include "sim/kernel_photos.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

struct PhotoEdgeSettings {
  std::string kernels;
  double kernels_pixels_per_mm = 26.0;  // RealSceneParams' default (docs/real-kernels.md, the photo scale)
  std::vector<std::string> scales;      // frame px/mm; default 26 (the photos' own), 20, 12, 8
};

struct MeanSd {
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  void add(double v) { sum += v, sum2 += v * v, ++n; }
  double mean() const { return n ? sum / n : NAN; }
  double sd() const { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : NAN; }
};

// The photo patch, padded with its background so that the edge profile
// (3 px outside) stays in the image, area-averaged to scale / photo scale.
cv::Mat frame_of(const cv::Mat& patch, double background, double factor) {
  const int pad = 40;
  cv::Mat padded;
  cv::copyMakeBorder(patch, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(background));
  if (factor == 1.0) return padded;
  cv::Mat small;  // INTER_AREA maps pixel corners to pixel corners: lengths scale by factor
  cv::resize(padded, small, cv::Size(), factor, factor, cv::INTER_AREA);
  return small;
}

// Feret length (px of frame) of the largest object of frame above threshold,
// its boundary refined with params.
double refined_feret_px(const cv::Mat& frame, double threshold, const rice::SubpixelEdgeParams& params) {
  cv::Mat binary;
  cv::threshold(frame, binary, threshold, 255, cv::THRESH_BINARY);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return NAN;
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (cv::contourArea(contours[i]) > cv::contourArea(contours[best])) best = i;
  if (contours[best].size() < 8) return NAN;
  return rice::sim::measure_outline(rice::refine_boundary_to_edge(frame, contours[best], params)).length_px;
}

struct Row {
  MeanSd b_minus_a, area_a, area_b, half_a, uniform_a;
};

}  // namespace

int run_photo_edges(int argc, char** argv) {
  PhotoEdgeSettings s;
  rice_cli::Options options(
      "rice-eval photo-edges --kernels DIR [OPTION...]",
      "The default sub-pixel boundary (area locator, corners restored) on the kernel photos themselves, no scene:\n"
      "each photo area-averaged to each --pixels-per-mm, segmented at half the contrast between its background and\n"
      "its median kernel grey, and the Feret length of the refined boundary compared with the photo's truth\n"
      "(definition A, the smooth outline of its mask, and B, its grey iso-contour at half contrast). Controls: the\n"
      "half-contrast locator on the same frames, and the photo's mask drawn in its median grey (no rim). Prints a\n"
      "Markdown table per variety and scale (mean / sd, mm).");
  options.text("kernels", "DIR", &s.kernels, "folder of single-kernel photos, one sub-folder per variety (required)")
      .real("kernels-pixels-per-mm", "V", &s.kernels_pixels_per_mm, "scale of the photos, photo pixels per mm")
      .texts("pixels-per-mm", "V", &s.scales, "frame scale (repeat; default 26, 20, 12, 8)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  if (s.kernels.empty()) return options.error("--kernels DIR is required");
  if (!(s.kernels_pixels_per_mm > 0.1 && s.kernels_pixels_per_mm <= 1000.0))
    return options.error("--kernels-pixels-per-mm must be in (0.1, 1000]");
  std::vector<double> scales;
  for (const std::string& v : s.scales) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || !(x > 0.5 && x <= s.kernels_pixels_per_mm))
      return options.error("--pixels-per-mm needs a number in (0.5, the photos' scale], not '" + v + "'");
    scales.push_back(x);
  }
  if (scales.empty()) scales = {s.kernels_pixels_per_mm, 20.0, 12.0, 8.0};
  try {
    const rice::sim::KernelPhotoSet set = rice::sim::load_kernel_photos(s.kernels);
    const double kppm = s.kernels_pixels_per_mm;
    rice::SubpixelEdgeParams area;  // ricelength's default (the side lines set per scale below)
    rice::SubpixelEdgeParams half = area;
    half.locator = rice::EdgeLocator::half_contrast;
    std::map<std::pair<int, double>, Row> rows;
    long failed = 0;
    for (const rice::sim::PhotoKernel& k : set.kernels) {
      const double a_mm = k.truth.length_px / kppm, b_mm = k.half_contrast_length_px / kppm;
      const double threshold = 0.5 * (k.background_grey + k.kernel_grey);
      cv::Mat uniform(k.grey.size(), CV_8UC1, cv::Scalar(k.background_grey));
      uniform.setTo(cv::Scalar(k.kernel_grey), k.mask);
      for (double ppm : scales) {
        const double f = ppm / kppm;
        // As measure_kernel at this scale: corner restoration's side lines cover at most 0.5 mm.
        area.corner_side_points = half.corner_side_points = rice::corner_side_points_at(
            ppm, rice::SubpixelEdgeParams().corner_side_points, rice::KernelMeasureParams().corner_side_max_mm);
        const cv::Mat photo = frame_of(k.grey, k.background_grey, f);
        const cv::Mat drawn = frame_of(uniform, k.background_grey, f);
        const double area_mm = refined_feret_px(photo, threshold, area) / ppm;
        const double half_mm = refined_feret_px(photo, threshold, half) / ppm;
        const double uniform_mm = refined_feret_px(drawn, threshold, area) / ppm;
        if (!std::isfinite(area_mm) || !std::isfinite(half_mm) || !std::isfinite(uniform_mm)) {
          ++failed;
          continue;
        }
        Row& r = rows[{k.variety, ppm}];
        r.b_minus_a.add(b_mm - a_mm);
        r.area_a.add(area_mm - a_mm);
        r.area_b.add(area_mm - b_mm);
        r.half_a.add(half_mm - a_mm);
        r.uniform_a.add(uniform_mm - a_mm);
      }
    }
    std::printf(
        "## The default length on the kernel photos themselves: %s (%zu photos), photos at %g px/mm\n\n"
        "Each photo area-averaged to the frame scale (no rotation, no scene), segmented at half contrast; error = "
        "Feret length of the refined boundary minus the truth, mm, mean / sd. Truth A: the smooth outline of the "
        "photo's mask (docs/real-kernels.md); B: the photo's grey iso-contour at half contrast. %ld measurements "
        "failed (no object).\n\n"
        "| variety | px/mm | n | B - A | default vs A | default vs B | half-contrast locator vs A | mask in one grey, "
        "default vs A |\n|---|---|---|---|---|---|---|---|\n",
        s.kernels.c_str(), set.kernels.size(), kppm, failed);
    for (const auto& [key, r] : rows) {
      std::printf("| %s | %g | %ld | %+.4f | %+.4f / %.4f | %+.4f / %.4f | %+.4f / %.4f | %+.4f / %.4f |\n",
                  set.varieties[static_cast<size_t>(key.first)].c_str(), key.second, r.area_a.n, r.b_minus_a.mean(),
                  r.area_a.mean(), r.area_a.sd(), r.area_b.mean(), r.area_b.sd(), r.half_a.mean(), r.half_a.sd(),
                  r.uniform_a.mean(), r.uniform_a.sd());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval photo-edges: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
