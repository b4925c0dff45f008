// rice-eval corners: how the sub-pixel boundary reads the Feret length of
// outlines with sharp corners (a kernel's break) and without (a kernel's
// round tip), on shapes rendered by exact area sampling (docs/length.md,
// "Sharp corners").
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../common/cli.h"
#include "length/subpixel_edge.h"
#include "sim/kernel_outline.h"
#include "sim/raster.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSupersample = 16;    // area sampling: 16 x 16 sub-pixels per pixel
constexpr int kBackground = 14;     // the simulator's background and kernel levels
constexpr int kKernelLevel = 185;

struct CornerSettings {
  long long shapes = 200;
  long long seed = 1;
  double noise = 0.0;
};

enum class Shape { ellipse, rectangle, slanted };
const char* shape_name(Shape s) {
  switch (s) {
    case Shape::ellipse: return "ellipse 5 x 2 mm (round tips)";
    case Shape::rectangle: return "rectangle 5 x 2 mm (right-angle corners)";
    case Shape::slanted: return "trapezoid 4.5 x 2 mm, one end slanted 35 deg (a 55 deg corner)";
  }
  return "";
}

// The outline in mm, centred on the origin.
std::vector<cv::Point2d> outline_mm(Shape shape) {
  std::vector<cv::Point2d> p;
  if (shape == Shape::ellipse) {
    for (int i = 0; i < 720; ++i) p.emplace_back(2.5 * std::cos(i * kPi / 360), 1.0 * std::sin(i * kPi / 360));
  } else if (shape == Shape::rectangle) {
    p = {{-2.5, -1.0}, {2.5, -1.0}, {2.5, 1.0}, {-2.5, 1.0}};
  } else {
    const double run = 2.0 * std::tan(35.0 * kPi / 180.0);
    p = {{-2.25, -1.0}, {2.25 - run, -1.0}, {2.25, 1.0}, {-2.25, 1.0}};
  }
  return p;
}

struct Errors {
  std::vector<double> plain, restored;  // Feret error, px
};

Errors measure(Shape shape, double ppm, const CornerSettings& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Errors e;
  const int size = static_cast<int>(std::ceil(6.5 * ppm)) + 12;
  for (long long i = 0; i < s.shapes; ++i) {
    const double angle = 2.0 * kPi * unit(rng);
    // One draw per statement: the order of a call's arguments is unspecified
    // (GCC drew the second first, clang the first); GCC's shapes kept.
    const double centre_y = 0.5 * size + unit(rng);
    const cv::Point2d centre(0.5 * size + unit(rng), centre_y);
    std::vector<cv::Point2d> px;  // continuous frame coordinates, pixel (u, v) covering [u, u+1)
    for (const cv::Point2d& q : outline_mm(shape)) {
      px.emplace_back(centre.x + ppm * (std::cos(angle) * q.x - std::sin(angle) * q.y),
                      centre.y + ppm * (std::sin(angle) * q.x + std::cos(angle) * q.y));
    }
    std::vector<cv::Point2d> fine_polygon;
    for (const cv::Point2d& q : px) fine_polygon.push_back(q * kSupersample);
    cv::Mat fine = cv::Mat::zeros(size * kSupersample, size * kSupersample, CV_8UC1);
    rice::sim::fill_polygon(fine, fine_polygon);
    cv::Mat fine_f, coverage;
    fine.convertTo(fine_f, CV_32F);
    cv::resize(fine_f, coverage, cv::Size(size, size), 0, 0, cv::INTER_AREA);
    cv::Mat light = kBackground + (kKernelLevel - kBackground) * coverage;
    if (s.noise > 0.0) {
      cv::Mat noise(light.size(), CV_32F);
      cv::RNG noise_rng(rng());
      noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, s.noise);
      light += noise;
    }
    cv::Mat frame;
    light.convertTo(frame, CV_8U);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(frame > (kBackground + kKernelLevel) / 2, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    size_t largest = 0;
    for (size_t c = 0; c < contours.size(); ++c)
      if (contours[c].size() > contours[largest].size()) largest = c;
    const double truth = rice::sim::feret_measure(px).length;
    rice::SubpixelEdgeParams params;
    params.restore_corners = false;
    e.plain.push_back(rice::sim::feret_measure(rice::refine_boundary_to_edge(frame, contours[largest], params)).length -
                      truth);
    params.restore_corners = true;
    e.restored.push_back(
        rice::sim::feret_measure(rice::refine_boundary_to_edge(frame, contours[largest], params)).length - truth);
  }
  return e;
}

void mean_sd(const std::vector<double>& x, double& mean, double& sd) {
  mean = 0.0;
  for (double v : x) mean += v;
  mean /= std::max<size_t>(x.size(), 1);
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  sd = x.size() > 1 ? std::sqrt(ss / (x.size() - 1)) : 0.0;
}

}  // namespace

int run_corners(int argc, char** argv) {
  CornerSettings s;
  rice_cli::Options options(
      "rice-eval corners [OPTION...]",
      "Renders an ellipse (round tips), a rectangle (right-angle corners) and a trapezoid with one end slanted 35\n"
      "degrees (a 55-degree corner, like a slanted break) by exact area sampling (16 x 16 sub-pixels) at 8, 12,\n"
      "20 and 24 px/mm, in random orientations and sub-pixel positions, and prints as Markdown the Feret length\n"
      "of the sub-pixel boundary (area locator) minus the shape's exact Feret length, without and with\n"
      "restore_corners.");
  options.integer("shapes", "N", &s.shapes, "shapes per kind and scale")
      .integer("seed", "S", &s.seed, "random seed")
      .real("noise", "SD", &s.noise, "sensor noise, grey-level standard deviation (0: none)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;
  if (s.shapes < 1 || s.shapes > 100000) return options.error("--shapes must be in [1, 100000]");
  if (s.seed < 0) return options.error("--seed must not be negative");
  if (!(s.noise >= 0.0 && s.noise <= 50.0)) return options.error("--noise must be in [0, 50]");
  std::printf(
      "## Feret length of sharp corners on the sub-pixel boundary\n\n"
      "%lld shapes per row, exact area sampling, background %d, kernel %d, noise sd %g; error = measured - exact "
      "Feret length, px (mean / sd) and mm (mean).\n\n"
      "| shape | px/mm | error px (corners as found) | error mm | error px (restore_corners) | error mm |\n"
      "|---|---|---|---|---|---|\n",
      s.shapes, kBackground, kKernelLevel, s.noise);
  std::mt19937_64 rng(static_cast<uint64_t>(s.seed));
  for (Shape shape : {Shape::ellipse, Shape::rectangle, Shape::slanted}) {
    for (double ppm : {8.0, 12.0, 20.0, 24.0}) {
      const Errors e = measure(shape, ppm, s, rng);
      double pm = 0, psd = 0, rm = 0, rsd = 0;
      mean_sd(e.plain, pm, psd);
      mean_sd(e.restored, rm, rsd);
      std::printf("| %s | %g | %+.3f / %.3f | %+.4f | %+.3f / %.3f | %+.4f |\n", shape_name(shape), ppm, pm, psd,
                  pm / ppm, rm, rsd, rm / ppm);
    }
  }
  std::printf("\n");
  return 0;
}

}  // namespace rice_eval
