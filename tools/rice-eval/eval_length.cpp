// rice-eval length: thesis §3.2 (quantisation, Tables 3.3-3.5) and §3.4
// (length definitions on head and broken kernels, Tables 3.10-3.12).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "kernel_eval_common.h"
#include "length/kernel_measure.h"
#include "calib/calibration.h"
#include "length/length_definition.h"
#include "length/plane_outline.h"
#include "length/principal_axis.h"
#include "subcommands.h"
#include "core/math_constants.h"

namespace rice_eval {

namespace {

using rice::kPi;
constexpr double kSigmaModelPx = 0.40824829046386301637;  // 1 / sqrt(6), theorems 3.1-3.3

struct LengthSettings {
  std::string part = "all";  // quantisation, definitions or all
  long ellipses = 1000;      // Exp. 3.5
  long placements = 1000;
  double quant_pixels_per_mm = 10.0;  // Exp. 3.5: 10 px per mm
  double aspect = 6.6 / 2.0;          // length / width of the ellipses (the thesis does not say)
  long frames = 200;
  double coverage = 0.03;
  double broken_fraction = 0.3;
  double pixels_per_mm = 12.0;
  long seed = 1;
  long threads = 2;
  std::string boundary = "both";  // subpixel, pixel-squares or both (Tables 3.10-3.12)
  rice::SubpixelEdgeParams edge;  // the sub-pixel boundary's edge search
  double corner_side_max_mm = rice::KernelMeasureParams().corner_side_max_mm;  // corner restoration's side lines
};

// ---------------------------------------------------------------- §3.2

enum class Orientation { fixed90, fixed45, random };

struct QuantisationErrors {
  std::vector<double> model_mm;       // ends rounded to pixel centres (§3.2.1)
  std::vector<double> rasterised_mm;  // PARALLELPRINCIPALAXIS of the rasterised ellipse
};

void quantisation_worker(const LengthSettings& s, Orientation orientation, long first, long last,
                         QuantisationErrors* out) {
  const double ppm = s.quant_pixels_per_mm;
  for (long e = first; e < last; ++e) {
    std::mt19937_64 rng(static_cast<uint64_t>(s.seed) * 1000003ULL + static_cast<uint64_t>(e));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double length_mm = 6.0 + 4.0 * unit(rng);  // Exp. 3.5: 6 to 10 mm
    const double a = 0.5 * length_mm * ppm, b = a / s.aspect;
    for (long p = 0; p < s.placements; ++p) {
      const double phi = orientation == Orientation::fixed90   ? 0.5 * kPi
                         : orientation == Orientation::fixed45 ? 0.25 * kPi
                                                               : 2.0 * kPi * unit(rng);
      const double c = std::cos(phi), sn = std::sin(phi);
      const double hx = std::sqrt(a * a * c * c + b * b * sn * sn), hy = std::sqrt(a * a * sn * sn + b * b * c * c);
      const double cx = hx + 2.0 + unit(rng), cy = hy + 2.0 + unit(rng);
      // The model: each end of the length line falls on the nearest pixel centre.
      const cv::Point2d e0(cx - a * c, cy - a * sn), e1(cx + a * c, cy + a * sn);
      const cv::Point2d q0(std::round(e0.x), std::round(e0.y)), q1(std::round(e1.x), std::round(e1.y));
      out->model_mm.push_back(cv::norm(q1 - q0) / ppm - length_mm);
      const cv::Mat mask = raster_ellipse(cx, cy, a, b, phi);
      const rice::AxisMeasure axis = rice::parallel_principal_axis(largest_contour(mask), mask, cv::Point(0, 0));
      out->rasterised_mm.push_back(axis.length / ppm - length_mm);
    }
  }
}

void print_quantisation(const LengthSettings& s) {
  std::printf("## Table 3.5: length error from quantisation (Exp. 3.5)\n\n");
  std::printf("%ld ellipses of 6 to 10 mm (length/width %.2f), %ld placements each (random sub-pixel position), "
              "%.0f px/mm; error = measured - true length, mm.\n\n",
              s.ellipses, s.aspect, s.placements, s.quant_pixels_per_mm);
  std::printf("| phi range | measure | n | mean | eps_sigma | skewness | kurtosis | thesis mean | thesis eps_sigma | "
              "thesis skewness | thesis kurtosis |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char* names[] = {"fixed 90 deg", "fixed 45 deg", "random 0-360 deg"};
  const double thesis_skew[] = {-0.013, -0.017, -0.005}, thesis_kurt[] = {2.377, 2.984, 2.560};
  const Orientation modes[] = {Orientation::fixed90, Orientation::fixed45, Orientation::random};
  double model_sd_px_random = NAN, raster_sd_px_random = NAN;
  for (int m = 0; m < 3; ++m) {
    const long n_threads = std::max(1L, std::min(s.threads, s.ellipses));
    std::vector<QuantisationErrors> parts(static_cast<size_t>(n_threads));
    std::vector<std::thread> workers;
    for (long t = 0; t < n_threads; ++t) {
      const long first = s.ellipses * t / n_threads, last = s.ellipses * (t + 1) / n_threads;
      workers.emplace_back(quantisation_worker, std::cref(s), modes[m], first, last, &parts[static_cast<size_t>(t)]);
    }
    for (auto& w : workers) w.join();
    QuantisationErrors all;
    for (const auto& p : parts) {
      all.model_mm.insert(all.model_mm.end(), p.model_mm.begin(), p.model_mm.end());
      all.rasterised_mm.insert(all.rasterised_mm.end(), p.rasterised_mm.begin(), p.rasterised_mm.end());
    }
    const SampleMoments model = sample_moments(all.model_mm), raster = sample_moments(all.rasterised_mm);
    std::printf("| %s | end-point model (§3.2.1) | %zu | %+.4f | %.4f | %+.3f | %.3f | 0 | 0.041 | %+.3f | %.3f |\n",
                names[m], model.n, model.mean, model.sd, model.skewness, model.kurtosis, thesis_skew[m],
                thesis_kurt[m]);
    std::printf("| %s | rasterised, PARALLELPRINCIPALAXIS | %zu | %+.4f | %.4f | %+.3f | %.3f | | | | |\n", names[m],
                raster.n, raster.mean, raster.sd, raster.skewness, raster.kurtosis);
    if (m == 2) {
      model_sd_px_random = model.sd * s.quant_pixels_per_mm;
      raster_sd_px_random = raster.sd * s.quant_pixels_per_mm;
    }
  }
  std::printf("\nRandom orientation, in pixels: end-point model sigma = %.4f px (theorems 3.1-3.3: 1/sqrt(6) = %.4f px); "
              "rasterised PARALLELPRINCIPALAXIS sigma = %.4f px.\n\n",
              model_sd_px_random, kSigmaModelPx, raster_sd_px_random);

  const int ns[] = {1, 2, 3, 4, 5, 10, 20, 50, 100, 200};
  std::printf("## Table 3.3: standard error SE = sigma / sqrt(n) of quantisation, pixels, sigma = 1/sqrt(6) "
              "(Exp. 3.4)\n\n| n |");
  for (int n : ns) std::printf(" %d |", n);
  std::printf("\n|---|");
  for (size_t i = 0; i < std::size(ns); ++i) std::printf("---|");
  std::printf("\n| SE (px) |");
  for (int n : ns) std::printf(" %.2f |", kSigmaModelPx / std::sqrt(n));
  std::printf("\n| thesis | 0.41 | 0.29 | 0.24 | 0.20 | 0.18 | 0.13 | 0.09 | 0.06 | 0.04 | 0.03 |\n\n");

  std::printf("## Table 3.4: confidence limits z x SE of quantisation, pixels (Exp. 3.4)\n\n"
              "Coverage is the normal probability of +-z; the thesis's label in brackets where it differs.\n\n| z | coverage |");
  for (int n : ns) std::printf(" n=%d |", n);
  std::printf("\n|---|---|");
  for (size_t i = 0; i < std::size(ns); ++i) std::printf("---|");
  std::printf("\n");
  const double zs[] = {1.0, 1.5, 1.96, 2.0, 2.576, 3.0};
  const char* thesis_labels[] = {"68.30%", "81.80%", "95.00%", "95.40%", "99.00%", "99.70%"};
  for (size_t i = 0; i < std::size(zs); ++i) {
    const double coverage = std::erf(zs[i] / std::sqrt(2.0)) * 100.0;
    char label[32];
    std::snprintf(label, sizeof label, "%.2f%%", coverage);
    std::printf("| %.3g | %s%s%s%s |", zs[i], label, std::string(label) == thesis_labels[i] ? "" : " (thesis ",
                std::string(label) == thesis_labels[i] ? "" : thesis_labels[i],
                std::string(label) == thesis_labels[i] ? "" : ")");
    for (int n : ns) std::printf(" %.2f |", zs[i] * kSigmaModelPx / std::sqrt(n));
    std::printf("\n");
  }
  std::printf("\nAt 12 px/mm, 3 SE for n = 5 is %.3f mm (thesis: 0.046 mm).\n\n",
              3.0 * kSigmaModelPx / std::sqrt(5.0) / 12.0);
}

// ---------------------------------------------------------------- §3.4

// Feret diameter of the boundary's mid-crack points (each boundary pixel
// centre +-0.5 px along x and y: where the edge to a 4-neighbour lies if it
// is halfway), a diagnostic beside the pixel-square convention.
double mid_crack_feret_px(const rice::Contour& contour) {
  std::vector<cv::Point2f> points;
  for (const cv::Point& p : contour) {
    points.emplace_back(p.x - 0.5f, p.y);
    points.emplace_back(p.x + 0.5f, p.y);
    points.emplace_back(p.x, p.y - 0.5f);
    points.emplace_back(p.x, p.y + 0.5f);
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  double best = 0.0;
  for (size_t i = 0; i < hull.size(); ++i)
    for (size_t j = i + 1; j < hull.size(); ++j) best = std::max(best, static_cast<double>(cv::norm(hull[i] - hull[j])));
  return best;
}

struct DefinitionErrors {
  std::vector<double> head_error, broken_error, head_length, broken_length;
  double seconds = 0.0;
  size_t measured = 0;
};

void print_definitions(const LengthSettings& s) {
  rice::sim::SimParams params;
  params.pixels_per_mm = s.pixels_per_mm;
  params.coverage = s.coverage;
  params.broken_fraction = s.broken_fraction;
  params.render_truth_mask = true;  // for the diagnosis below
  rice::sim::ChuteSimulator simulator(params, static_cast<uint64_t>(s.seed));
  const rice::Calibration calibration = rice::Calibration::uniform(s.pixels_per_mm);
  const auto& definitions = rice::all_length_definitions();
  std::vector<rice::BoundaryModel> boundaries;
  if (s.boundary != "pixel-squares") boundaries.push_back(rice::BoundaryModel::subpixel);
  if (s.boundary != "subpixel") boundaries.push_back(rice::BoundaryModel::pixel_squares);
  // errors[b][d]: boundary model b, definition d.
  std::vector<std::vector<DefinitionErrors>> errors(boundaries.size(),
                                                    std::vector<DefinitionErrors>(definitions.size()));
  std::vector<std::vector<double>> width_error(boundaries.size());
  std::vector<double> truth_mask_feret_error[2], mid_crack_feret_error[2];
  size_t kernels = 0, head = 0, broken = 0;
  for (long f = 0; f < s.frames; ++f) {
    const rice::sim::SimFrame frame = simulator.next_frame();
    const std::vector<rice::SegmentedObject> truth_objects =
        rice::extract_objects(frame.truth_mask, rice::PostFilterParams{});
    for (const MatchedObject& m : segment_and_match(frame, thesis_post_filters_at(s.pixels_per_mm))) {
      if (m.object.flag != rice::SegmentFlag::kept || !m.truth_single(frame)) continue;
      const rice::sim::KernelTruth& truth = frame.kernels[static_cast<size_t>(m.truth[0])];
      ++kernels;
      ++(truth.broken ? broken : head);
      mid_crack_feret_error[truth.broken].push_back(mid_crack_feret_px(m.object.contour) / s.pixels_per_mm -
                                                    truth.length_mm);
      for (const rice::SegmentedObject& t : truth_objects) {
        if (cv::norm(t.centroid_px - m.object.centroid_px) > 2.0) continue;
        rice::KernelMeasureParams mp;
        mp.pixels_per_mm = s.pixels_per_mm;
        mp.definition = rice::LengthDefinition::rotating_calipers;
        truth_mask_feret_error[truth.broken].push_back(
            rice::measure_kernel(t.contour, t.area_px, mp).length_mm - truth.length_mm);
        break;
      }
      for (size_t b = 0; b < boundaries.size(); ++b) {
        for (size_t d = 0; d < definitions.size(); ++d) {
          rice::KernelMeasureParams mp;
          mp.definition = definitions[d];
          mp.boundary = boundaries[b];
          mp.edge = s.edge;
          mp.corner_side_max_mm = s.corner_side_max_mm;
          const auto start = std::chrono::steady_clock::now();
          const rice::KernelMeasure km =
              rice::measure_kernel(frame.image, m.object.contour, m.object.area_px, mp, calibration);
          DefinitionErrors& e = errors[b][d];
          e.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ++e.measured;
          (truth.broken ? e.broken_error : e.head_error).push_back(km.length_mm - truth.length_mm);
          (truth.broken ? e.broken_length : e.head_length).push_back(km.length_mm);
          if (definitions[d] == rice::LengthDefinition::parallel_principal_axis)
            width_error[b].push_back(km.width_mm - truth.width_mm);
        }
      }
    }
  }
  std::printf("## Tables 3.10 / 3.11: length error per definition on simulated kernels (Exp. 3.8 / 3.9)\n\n");
  std::printf("%ld simulated frames (seed %ld, %.0f px/mm, coverage %.3f, broken fraction %.2f), default "
              "SMOOTHHYBRIDHIST segmentation and post filters; every object that is one truth-single kernel "
              "(%zu kernels: %zu head, %zu broken), measured by measure_kernel(frame, contour, area, params, "
              "Calibration::uniform(%.0f)) under each boundary model (sub-pixel: %s locator, corners %s). "
              "Error = measured - truth, where truth is the "
              "Feret (longest caliper) length of the kernel's outline. Thesis figures: SMOOTHHYBRIDHIST rows, 8 mm "
              "lens, real kernels against Vernier calipers, each the mean over 10 images of a grain.\n\n",
              s.frames, s.seed, s.pixels_per_mm, s.coverage, s.broken_fraction, kernels, head, broken,
              s.pixels_per_mm, s.edge.locator == rice::EdgeLocator::area ? "area" : "half-contrast",
              s.edge.restore_corners ? "restored" : "not restored");
  const double t310_len[] = {6.567, 6.774, 6.774, 6.499, 6.774, 6.285, 6.378};
  const double t310_sd[] = {0.095, 0.046, 0.046, 0.090, 0.046, 0.568, 0.476};
  const double t310_mu[] = {-0.245, -0.038, -0.037, -0.312, -0.037, -0.526, -0.434};
  const double t311_len[] = {3.844, 4.129, 4.149, 3.831, 4.149, 4.025, 3.985};
  const double t311_sd[] = {0.117, 0.067, 0.055, 0.075, 0.056, 0.189, 0.150};
  const double t311_mu[] = {-0.122, 0.163, 0.183, -0.135, 0.183, 0.059, 0.019};
  const double t312_us[] = {329, 27, 73, 78, 101, 23, 25};
  for (size_t b = 0; b < boundaries.size(); ++b) {
    for (int is_broken = 0; is_broken < 2; ++is_broken) {
      std::printf("### %s kernels, %s boundary (Table %s)\n\n| definition | mean length (mm) | eps_sigma (mm) | "
                  "eps_mu (mm) | thesis mean length | thesis eps_sigma | thesis eps_mu |\n"
                  "|---|---|---|---|---|---|---|\n",
                  is_broken ? "Broken" : "Head", rice::to_string(boundaries[b]), is_broken ? "3.11" : "3.10");
      for (size_t d = 0; d < definitions.size(); ++d) {
        const DefinitionErrors& e = errors[b][d];
        const SampleMoments len = sample_moments(is_broken ? e.broken_length : e.head_length);
        const SampleMoments err = sample_moments(is_broken ? e.broken_error : e.head_error);
        std::printf("| %s | %.3f | %.3f | %+.3f | %.3f | %.3f | %+.3f |\n", rice::thesis_name(definitions[d]),
                    len.mean, err.sd, err.mean, is_broken ? t311_len[d] : t310_len[d],
                    is_broken ? t311_sd[d] : t310_sd[d], is_broken ? t311_mu[d] : t310_mu[d]);
      }
      std::printf("\n");
    }
    const SampleMoments w = sample_moments(width_error[b]);
    std::printf("Width along the minor axis (%s boundary) against the truth caliper width: eps_mu %+.3f mm, "
                "eps_sigma %.3f mm.\n\n",
                rice::to_string(boundaries[b]), w.mean, w.sd);
  }

  std::printf("## Where the pixel-square error comes from (ROTATINGCALIPERS, pixel squares)\n\n| kernels | truth mask "
              "(pixels >= half covered) | segmented, mid-crack points |\n|---|---|---|\n");
  for (int is_broken = 0; is_broken < 2; ++is_broken) {
    const SampleMoments mask = sample_moments(truth_mask_feret_error[is_broken]);
    const SampleMoments mid = sample_moments(mid_crack_feret_error[is_broken]);
    std::printf("| %s | %+.3f / %.3f | %+.3f / %.3f |\n", is_broken ? "broken" : "head", mask.mean, mask.sd, mid.mean,
                mid.sd);
  }
  std::printf("\n(eps_mu / eps_sigma, mm.)\n\n");

  std::printf("## Table 3.12: mean time per kernel (measure_kernel: boundary, length, width, area, perimeter)\n\n"
              "| definition |");
  for (const rice::BoundaryModel b : boundaries) std::printf(" %s (us) |", rice::to_string(b));
  std::printf(" thesis (us, Matlab) |\n|---|");
  for (size_t b = 0; b < boundaries.size(); ++b) std::printf("---|");
  std::printf("---|\n");
  for (size_t d = 0; d < definitions.size(); ++d) {
    std::printf("| %s |", rice::thesis_name(definitions[d]));
    for (size_t b = 0; b < boundaries.size(); ++b)
      std::printf(" %.1f |", 1e6 * errors[b][d].seconds / std::max<size_t>(1, errors[b][d].measured));
    std::printf(" %.0f |\n", t312_us[d]);
  }
  std::printf("\n## Acceptance: |eps_mu| <= 0.03 mm and eps_sigma <= 0.06 mm, head and broken\n\n");
  for (size_t b = 0; b < boundaries.size(); ++b) {
    for (size_t d = 0; d < definitions.size(); ++d) {
      const SampleMoments h = sample_moments(errors[b][d].head_error), k = sample_moments(errors[b][d].broken_error);
      const bool pass = std::abs(h.mean) <= 0.03 && h.sd <= 0.06 && std::abs(k.mean) <= 0.03 && k.sd <= 0.06;
      std::printf("- %s, %s: head %+.4f / %.4f, broken %+.4f / %.4f: %s\n", rice::to_string(boundaries[b]),
                  rice::thesis_name(definitions[d]), h.mean, h.sd, k.mean, k.sd, pass ? "PASS" : "fail");
    }
  }
  std::printf("\n");
}

}  // namespace

int run_length(int argc, char** argv) {
  LengthSettings s;
  const std::vector<EvalOption> options{
      {"part", "WHICH", "quantisation (Tables 3.3-3.5), definitions (Tables 3.10-3.12) or all [all]",
       [&](const std::string& v) {
         if (v != "quantisation" && v != "definitions" && v != "all")
           throw std::invalid_argument("--part: '" + v + "' is not quantisation, definitions or all");
         s.part = v;
       }},
      {"ellipses", "N", "Exp. 3.5: ellipses of 6 to 10 mm [1000]",
       [&](const std::string& v) { s.ellipses = parse_count("ellipses", v, 1, 1000000); }},
      {"placements", "N", "Exp. 3.5: placements per ellipse [1000]",
       [&](const std::string& v) { s.placements = parse_count("placements", v, 1, 1000000); }},
      {"quant-pixels-per-mm", "V", "Exp. 3.5 scale [10]",
       [&](const std::string& v) { s.quant_pixels_per_mm = parse_number("quant-pixels-per-mm", v, 1, 100); }},
      {"aspect", "V", "Exp. 3.5 ellipse length / width [3.3]",
       [&](const std::string& v) { s.aspect = parse_number("aspect", v, 1, 20); }},
      {"frames", "N", "simulated frames for Tables 3.10-3.12 [200]",
       [&](const std::string& v) { s.frames = parse_count("frames", v, 1, 100000); }},
      {"coverage", "V", "simulated coverage [0.03]",
       [&](const std::string& v) { s.coverage = parse_number("coverage", v, 0.001, 0.5); }},
      {"broken-fraction", "V", "simulated share of broken kernels [0.3]",
       [&](const std::string& v) { s.broken_fraction = parse_number("broken-fraction", v, 0, 1); }},
      {"pixels-per-mm", "V", "simulated scale for Tables 3.10-3.12 [12]",
       [&](const std::string& v) { s.pixels_per_mm = parse_number("pixels-per-mm", v, 4, 100); }},
      {"seed", "S", "random seed [1]", [&](const std::string& v) { s.seed = parse_count("seed", v, 0, 1L << 40); }},
      {"boundary", "MODEL", "boundary model for Tables 3.10-3.12: subpixel, pixel-squares or both [both]",
       [&](const std::string& v) {
         if (v != "both") rice::parse_boundary_model(v);  // throws naming the accepted values
         s.boundary = v;
       }},
      {"edge-locator", "NAME", "sub-pixel edge locator: area or half-contrast [area]",
       [&](const std::string& v) {
         if (v != "area" && v != "half-contrast")
           throw std::invalid_argument("--edge-locator: '" + v + "' is not area or half-contrast");
         s.edge.locator = v == "area" ? rice::EdgeLocator::area : rice::EdgeLocator::half_contrast;
       }},
      {"restore-corners", "yes|no", "sub-pixel boundary: restore convex corners [yes]",
       [&](const std::string& v) {
         if (v != "yes" && v != "no") throw std::invalid_argument("--restore-corners: '" + v + "' is not yes or no");
         s.edge.restore_corners = v == "yes";
       }},
      {"corner-side-max-mm", "V",
       "sub-pixel boundary: corner restoration's side lines cover at most this much (0: always 6 points) [0.5]",
       [&](const std::string& v) {
         char* end = nullptr;
         const double x = std::strtod(v.c_str(), &end);
         if (v.empty() || *end || !(x >= 0.0 && x <= 100.0))
           throw std::invalid_argument("--corner-side-max-mm needs a number in [0, 100], not '" + v + "'");
         s.corner_side_max_mm = x;
       }},
      {"threads", "N", "threads for Exp. 3.5 [2]",
       [&](const std::string& v) { s.threads = parse_count("threads", v, 1, 64); }},
  };
  bool help = false;
  if (!parse_eval_options(argc, argv, options, &help, "length")) return 2;
  if (help) {
    std::printf(
        "Usage: rice-eval length [OPTION...]\n"
        "Prints, as Markdown, the quantisation experiments of thesis §3.2 (Table 3.5 from\n"
        "rasterised ellipses; Tables 3.3 and 3.4 from sigma = 1/sqrt(6) px) and the length\n"
        "definitions of §3.4 on simulated head and broken kernels against the simulator's\n"
        "truth (Tables 3.10, 3.11 and the per-kernel time of Table 3.12), under the sub-pixel\n"
        "boundary and the pixel-square boundary (KernelMeasureParams::boundary).\n");
    print_eval_options(options);
    return 0;
  }
  try {
    if (s.part != "definitions") print_quantisation(s);
    if (s.part != "quantisation") print_definitions(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval length: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
