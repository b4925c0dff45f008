// rice-eval tumbling: foreshortening of kernels tilted out of the glass plane
// (thesis §4.3): Exp. 4.5 (mean observed length error against tilt for a
// line, an ellipse and a rectangle), Exp. 4.6 / Table 4.5 (Monte Carlo of
// tumbling rates), and the same rates through the simulator and the chain.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "kernel_eval_common.h"
#include "length/kernel_measure.h"
#include "length/principal_axis.h"
#include "singles/lwc.h"
#include "subcommands.h"
#include "core/math_constants.h"

namespace rice_eval {

namespace {

using rice::kPi;
constexpr double kMeanLengthMm = 6.369;  // Exp. 4.6
constexpr double kLengthSdMm = 0.56;

struct TumblingSettings {
  long line_shapes = 50000;  // Exp. 4.5: 50,000 lengths per tilt
  long raster_shapes = 5000;
  long monte_carlo = 1000000;  // Exp. 4.6
  long frames = 60;
  double pixels_per_mm = 12.0;
  double aspect = 6.6 / 2.0;
  long seed = 1;
};

std::vector<double> tilt_grid() {
  std::vector<double> tilts;
  for (int t = 0; t <= 20; ++t) tilts.push_back(t);
  for (int t = 25; t <= 90; t += 5) tilts.push_back(t);
  return tilts;
}

// Mean observed - true length (mm) at a tilt, for shape 0 line, 1 ellipse, 2 rectangle.
double mean_error(const TumblingSettings& s, int shape, double tilt_deg, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> length_mm(kMeanLengthMm, kLengthSdMm);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double foreshortening = std::cos(tilt_deg * kPi / 180.0);
  const long n = shape == 0 ? s.line_shapes : s.raster_shapes;
  double sum = 0.0;
  for (long i = 0; i < n; ++i) {
    const double length = std::max(1.0, length_mm(rng));
    if (shape == 0) {
      sum += length * foreshortening - length;
      continue;
    }
    const double ppm = s.pixels_per_mm;
    const double seen = std::max(length * foreshortening * ppm, 1.0), width = length / s.aspect * ppm;
    const double phi = kPi * unit(rng);
    const double extent = 0.5 * std::max(seen, width) + 3.0;
    const double cx = extent + unit(rng), cy = extent + unit(rng);
    const cv::Mat mask = shape == 1 ? raster_ellipse(cx, cy, 0.5 * seen, 0.5 * width, phi)
                                    : raster_rectangle(cx, cy, seen, width, phi);
    const rice::Contour contour = largest_contour(mask);
    if (contour.empty()) {
      sum -= length;
      continue;
    }
    sum += rice::parallel_principal_axis(contour, mask, cv::Point(0, 0)).length / ppm - length;
  }
  return sum / n;
}

}  // namespace

int run_tumbling(int argc, char** argv) {
  TumblingSettings s;
  const std::vector<EvalOption> options{
      {"line-shapes", "N", "Exp. 4.5: lines per tilt [50000]",
       [&](const std::string& v) { s.line_shapes = parse_count("line-shapes", v, 1, 10000000); }},
      {"raster-shapes", "N", "Exp. 4.5: rasterised ellipses and rectangles per tilt [5000]",
       [&](const std::string& v) { s.raster_shapes = parse_count("raster-shapes", v, 1, 10000000); }},
      {"monte-carlo", "N", "Exp. 4.6: kernel lengths [1000000]",
       [&](const std::string& v) { s.monte_carlo = parse_count("monte-carlo", v, 100, 100000000); }},
      {"frames", "N", "simulated frames per tumbling rate for the chain table [60]",
       [&](const std::string& v) { s.frames = parse_count("frames", v, 1, 100000); }},
      {"pixels-per-mm", "V", "scale of the rasterised shapes and the simulator [12]",
       [&](const std::string& v) { s.pixels_per_mm = parse_number("pixels-per-mm", v, 4, 100); }},
      {"seed", "S", "random seed [1]", [&](const std::string& v) { s.seed = parse_count("seed", v, 0, 1L << 40); }},
  };
  bool help = false;
  if (!parse_eval_options(argc, argv, options, &help, "tumbling")) return 2;
  if (help) {
    std::printf(
        "Usage: rice-eval tumbling [OPTION...]\n"
        "Prints, as Markdown, thesis §4.3: Exp. 4.5 (mean observed length error against the\n"
        "tilt out of the glass plane, for a line, a rasterised ellipse and a rasterised\n"
        "rectangle of N(6.369, 0.56) mm, length/width 3.3, measured PARALLELPRINCIPALAXIS),\n"
        "Table 4.5 (Monte Carlo of tumbling rates with the ellipse curve, as Exp. 4.6) and\n"
        "the same rates through the chute simulator and the chain (100 %% head kernels, as Exp. 4.7).\n");
    print_eval_options(options);
    return 0;
  }
  try {
    const std::vector<double> tilts = tilt_grid();
    std::vector<double> curves[3];
    std::printf("## Exp. 4.5: mean observed length error (mm) against tilt\n\n"
                "Lengths N(%.3f, %.2f) mm; line analytic (%ld per tilt), ellipse and rectangle rasterised at %.0f "
                "px/mm in a random in-plane orientation and sub-pixel position (%ld per tilt), measured "
                "PARALLELPRINCIPALAXIS.\n\n| tilt (deg) | line | ellipse | rectangle |\n|---|---|---|---|\n",
                kMeanLengthMm, kLengthSdMm, s.line_shapes, s.pixels_per_mm, s.raster_shapes);
    for (size_t i = 0; i < tilts.size(); ++i) {
      for (int shape = 0; shape < 3; ++shape)
        curves[shape].push_back(mean_error(s, shape, tilts[i], static_cast<uint64_t>(s.seed) * 7919ULL + i * 3 + shape));
      std::printf("| %.0f | %+.3f | %+.3f | %+.3f |\n", tilts[i], curves[0][i], curves[1][i], curves[2][i]);
    }
    const char* names[] = {"line", "ellipse", "rectangle"};
    std::printf("\nFirst tilt at which the mean error relative to the flat shape reaches -0.1 mm (thesis: line 11, "
                "ellipse 17 deg):");
    for (int shape = 0; shape < 3; ++shape) {
      double reached = NAN;
      for (size_t i = 0; i < tilts.size(); ++i)
        if (curves[shape][i] - curves[shape][0] <= -0.1) {
          reached = tilts[i];
          break;
        }
      std::printf(" %s %.0f deg%s", names[shape], reached, shape < 2 ? "," : ".\n\n");
    }

    // Exp. 4.6 / Table 4.5: the ellipse curve (relative to flat) applied to a share of kernels.
    auto ellipse_error = [&](double tilt) {
      const auto it = std::upper_bound(tilts.begin(), tilts.end(), tilt);
      const size_t hi = std::min<size_t>(tilts.size() - 1, static_cast<size_t>(it - tilts.begin()));
      const size_t lo = hi == 0 ? 0 : hi - 1;
      const double t = tilts[hi] == tilts[lo] ? 0.0 : (tilt - tilts[lo]) / (tilts[hi] - tilts[lo]);
      return (1.0 - t) * (curves[1][lo] - curves[1][0]) + t * (curves[1][hi] - curves[1][0]);
    };
    std::mt19937_64 rng(static_cast<uint64_t>(s.seed));
    std::normal_distribution<double> length_mm(kMeanLengthMm, kLengthSdMm);
    std::vector<double> lengths(static_cast<size_t>(s.monte_carlo));
    for (double& l : lengths) l = length_mm(rng);
    const double tau = 0.75 * kMeanLengthMm;
    std::printf("## Table 4.5: Monte Carlo of tumbling rates (Exp. 4.6)\n\n%ld lengths N(%.3f, %.2f) mm; a share of "
                "them, picked at random, tilted uniformly in 0-90 deg and shortened by the ellipse curve above; "
                "broken = shorter than 3/4 x %.3f = %.3f mm.\n\n| tumbling %% | mean length | distorted length | "
                "error (mm) | broken %% | thesis error | thesis broken %% |\n|---|---|---|---|---|---|---|\n",
                s.monte_carlo, kMeanLengthMm, kLengthSdMm, kMeanLengthMm, tau);
    const double rates[] = {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0};
    const double thesis_error[] = {0.000, -0.001, -0.006, -0.012, -0.025, -0.063, -0.125, -0.250};
    const double thesis_broken[] = {0.2, 0.2, 0.4, 0.6, 1.0, 2.2, 4.2, 8.3};
    for (size_t r = 0; r < std::size(rates); ++r) {
      std::vector<size_t> order(lengths.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), rng);
      const size_t tumbling = static_cast<size_t>(std::llround(rates[r] / 100.0 * lengths.size()));
      std::uniform_real_distribution<double> tilt(0.0, 90.0);
      std::vector<double> seen = lengths;
      for (size_t k = 0; k < tumbling; ++k) seen[order[k]] += ellipse_error(tilt(rng));
      double mean = 0.0, mean_seen = 0.0;
      size_t broken = 0;
      for (size_t i = 0; i < seen.size(); ++i) {
        mean += lengths[i];
        mean_seen += seen[i];
        broken += seen[i] < tau;
      }
      mean /= seen.size();
      mean_seen /= seen.size();
      std::printf("| %.1f | %.3f | %.3f | %+.3f | %.2f | %+.3f | %.1f |\n", rates[r], mean, mean_seen, mean_seen - mean,
                  100.0 * broken / seen.size(), thesis_error[r], thesis_broken[r]);
    }

    // The same through the simulator and the chain (cf. Exp. 4.7: 100 % head rice).
    std::printf("\n## Tumbling through the simulator and the chain (100 %% head kernels, cf. Exp. 4.7)\n\n"
                "%ld frames per rate, coverage 0.042, %.0f px/mm, tilts uniform in 0-90 deg; default "
                "segmentation, LWC and ricelength's default length (ROTATINGCALIPERS, sub-pixel boundary); detected singles against the truth of the kernel "
                "they hold (its length lying flat).\n\n| tumbling %% | detected singles | mean length error (mm) | "
                "broken %% (tau 4.95 mm) |\n|---|---|---|---|\n",
                s.frames, s.pixels_per_mm);
    for (double rate : {0.0, 2.0, 5.0, 10.0, 20.0}) {
      rice::sim::SimParams params;
      params.broken_fraction = 0.0;
      params.coverage = 0.042;
      params.pixels_per_mm = s.pixels_per_mm;
      params.tumbling_fraction = rate / 100.0;
      rice::sim::ChuteSimulator simulator(params, static_cast<uint64_t>(s.seed));
      rice::LwcParams lwc;
      rice::KernelMeasureParams measure;
      measure.pixels_per_mm = s.pixels_per_mm;
      std::vector<double> errors;
      size_t broken = 0;
      for (long f = 0; f < s.frames; ++f) {
        const rice::sim::SimFrame frame = simulator.next_frame();
        for (const MatchedObject& m : segment_and_match(frame, thesis_post_filters_at(s.pixels_per_mm))) {
          if (m.object.flag != rice::SegmentFlag::kept || m.truth.size() != 1) continue;
          if (!rice::detect_single(m.object.contour, lwc, s.pixels_per_mm).single) continue;
          const double length = rice::measure_kernel(frame.image, m.object.contour, m.object.area_px, measure).length_mm;
          errors.push_back(length - frame.kernels[static_cast<size_t>(m.truth[0])].length_mm);
          broken += length < 0.75 * params.head_length_mm;
        }
      }
      const SampleMoments e = sample_moments(errors);
      std::printf("| %.1f | %zu | %+.3f | %.2f |\n", rate, errors.size(), e.mean,
                  100.0 * broken / std::max<size_t>(1, errors.size()));
    }
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval tumbling: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
