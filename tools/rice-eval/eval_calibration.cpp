// rice-eval calibration: kernels of known length measured all over a
// distorted field (issue #4 acceptance; thesis §3.1): each calibration method
// is fitted on a simulated target seen through a lens preset, then simulated
// rice seen through the same lens is segmented, singles are detected and
// measured through the calibration, and the mean length error is compared
// between the centre of the field and its outer third.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "calib/calibration_fit.h"
#include "kernel_eval_common.h"
#include "length/kernel_measure.h"
#include "sim/target_render.h"
#include "singles/lwc.h"
#include "subcommands.h"

namespace rice_eval {

namespace {

struct CalibrationEvalSettings {
  std::string lens = "8mm";
  long frames = 60;
  double coverage = 0.08;
  double pixels_per_mm = 12.0;
  double target_rotation_deg = 3.0;
  long seed = 1;
};

// Radial zones of the field: r / half-diagonal in [0, 1/3), [1/3, 2/3), [2/3, 1].
constexpr int kZones = 3;
int zone_of(cv::Point2d p, cv::Size size) {
  const double cx = (size.width - 1) / 2.0, cy = (size.height - 1) / 2.0;
  const double r = std::hypot(p.x - cx, p.y - cy) / std::hypot(cx, cy);
  return std::min(kZones - 1, static_cast<int>(r * kZones));
}

}  // namespace

int run_calibration(int argc, char** argv) {
  CalibrationEvalSettings s;
  const std::vector<EvalOption> options{
      {"lens", "NAME", "lens preset of the simulated camera: none, 8mm, 16mm [8mm]",
       [&](const std::string& v) { s.lens = v; }},
      {"frames", "N", "simulated rice frames [60]",
       [&](const std::string& v) { s.frames = parse_count("frames", v, 1, 100000); }},
      {"coverage", "C", "share of the frame covered by kernels [0.08]",
       [&](const std::string& v) { s.coverage = parse_number("coverage", v, 0.001, 0.5); }},
      {"pixels-per-mm", "V", "scale at the image centre, and the uncalibrated scale [12]",
       [&](const std::string& v) { s.pixels_per_mm = parse_number("pixels-per-mm", v, 2, 100); }},
      {"target-rotation-deg", "A", "rotation of the target the calibration is fitted on [3]",
       [&](const std::string& v) { s.target_rotation_deg = parse_number("target-rotation-deg", v, -360, 360); }},
      {"seed", "S", "random seed (target: S, rice: S + 1) [1]",
       [&](const std::string& v) { s.seed = parse_count("seed", v, 0, 1L << 40); }},
  };
  bool help = false;
  if (!parse_eval_options(argc, argv, options, &help, "calibration")) return 2;
  if (help) {
    std::printf(
        "Usage: rice-eval calibration [OPTION...]\n"
        "Prints, as Markdown, the mean length error of simulated single kernels by zone of the\n"
        "field (centre third, middle, outer third of the half-diagonal) when measured through\n"
        "each calibration method (PRM, SLSE, LSE, BDM; thesis §3.1) fitted on a simulated target\n"
        "seen through the same lens, and with the uniform scale (UNCALIBRATED). Default chain:\n"
        "SMOOTHHYBRIDHIST, LWC, ROTATINGCALIPERS on the sub-pixel boundary; truth: the\n"
        "simulator's Feret length of each kernel lying on the chute plane.\n");
    print_eval_options(options);
    return 0;
  }
  try {
    rice::sim::TargetRenderParams target;
    target.lens = rice::sim::lens_preset(s.lens, s.pixels_per_mm);
    target.rotation_deg = s.target_rotation_deg;
    const rice::sim::RenderedTarget rendered = rice::sim::render_target(target, static_cast<uint64_t>(s.seed));
    const rice::TargetDetection detection = rice::detect_target(rendered.image, rice::TargetParams{});
    const cv::Size size(target.width, target.height);

    struct Row {
      std::string name;
      rice::Calibration calibration;
      std::vector<double> errors[kZones];
    };
    std::vector<Row> rows;
    rows.push_back({"UNCALIBRATED", rice::Calibration::uniform(s.pixels_per_mm), {}});
    for (rice::CalibrationMethod m : {rice::CalibrationMethod::prm, rice::CalibrationMethod::slse,
                                      rice::CalibrationMethod::lse, rice::CalibrationMethod::bdm}) {
      rice::CalibrationFitParams fit;
      fit.method = m;
      rows.push_back({rice::thesis_name(m), rice::fit_calibration(detection, size, fit), {}});
    }

    rice::sim::SimParams params;
    params.coverage = s.coverage;
    params.broken_fraction = 0.2;
    params.pixels_per_mm = s.pixels_per_mm;
    params.lens = target.lens;
    rice::sim::ChuteSimulator simulator(params, static_cast<uint64_t>(s.seed) + 1);
    rice::LwcParams lwc;
    const rice::KernelMeasureParams measure;
    for (long f = 0; f < s.frames; ++f) {
      const rice::sim::SimFrame frame = simulator.next_frame();
      for (const MatchedObject& m : segment_and_match(frame, thesis_post_filters_at(s.pixels_per_mm))) {
        if (m.object.flag != rice::SegmentFlag::kept || !m.truth_single(frame)) continue;
        if (!rice::detect_single(m.object.contour, lwc, s.pixels_per_mm).single) continue;
        const rice::sim::KernelTruth& truth = frame.kernels[static_cast<size_t>(m.truth[0])];
        const int zone = zone_of(truth.centroid_px, size);
        for (Row& row : rows) {
          const double length =
              rice::measure_kernel(frame.image, m.object.contour, m.object.area_px, measure, row.calibration)
                  .length_mm;
          row.errors[zone].push_back(length - truth.length_mm);
        }
      }
    }

    std::printf("## Length error by position in the field, lens %s\n\n"
                "Calibrations fitted on one target image (%zu control points, rotated %.1f deg); %ld rice frames "
                "at coverage %.2f (seed %ld). Mean measured - true length in mm (standard error), single kernels "
                "only; zones by distance from the centre over the half-diagonal.\n\n"
                "| method | centre (< 1/3) | middle | outer (>= 2/3) | outer - centre |\n|---|---|---|---|---|\n",
                s.lens.c_str(), detection.points.size(), s.target_rotation_deg, s.frames, s.coverage, s.seed + 1);
    for (const Row& row : rows) {
      std::printf("| %s |", row.name.c_str());
      double means[kZones];
      for (int z = 0; z < kZones; ++z) {
        const SampleMoments e = sample_moments(row.errors[z]);
        means[z] = e.mean;
        std::printf(" %+.3f (%.3f, n %zu) |", e.mean, e.sd / std::sqrt(std::max<size_t>(1, e.n)), e.n);
      }
      std::printf(" %+.3f |\n", means[kZones - 1] - means[0]);
    }
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-eval calibration: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rice_eval
