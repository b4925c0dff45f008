// rice-visibility: estimates p(v|l), the probability that a kernel of length l
// is single and wholly in view (thesis §4.4, eq. 4.11), from labelled data,
// and writes the model file ricebatch bias-correction=bayes reads.
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/cli.h"
#include "common/real_visibility.h"
#include "common/sim_visibility.h"
#include "io/thumbnail_folder.h"
#include "length/kernel_measure.h"
#include "sim/chute_sim.h"
#include "stats/visibility_model.h"

namespace {

// A labelled thumbnail folder: every connected region of every thumbnail is one
// kernel (a person separates touching kernels by cutting them apart, as in
// Exp. 4.8); visible when its folder is "single".
std::vector<rice::VisibilitySample> from_thumbnails(const std::string& dir, double pixels_per_mm) {
  std::vector<rice::VisibilitySample> samples;
  rice::KernelMeasureParams mp;
  mp.pixels_per_mm = pixels_per_mm;
  int64_t group = 0;  // the regions of one thumbnail (a touching pair cut apart) are one draw
  for (const rice::LabelledThumbnail& t : rice::read_thumbnail_folder(dir)) {
    ++group;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(t.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (const auto& c : contours) {
      const double area_px = cv::contourArea(c) + static_cast<double>(c.size()) / 2 + 1;  // Pick: enough for length
      const rice::KernelMeasure m = rice::measure_kernel(c, area_px, mp);
      samples.push_back({m.length_mm, t.label == "single", group});
    }
  }
  return samples;
}

void print_bins(const std::vector<rice::VisibilitySample>& samples, double bin_mm, const rice::VisibilityModel& m) {
  std::map<long, std::pair<size_t, size_t>> bins;
  for (const auto& s : samples) {
    auto& b = bins[static_cast<long>(s.length_mm / bin_mm)];
    b.first++;
    b.second += s.visible;
  }
  std::printf("%10s %8s %8s %10s %10s\n", "length mm", "kernels", "visible", "p(v|l)", "fit");
  for (const auto& [i, c] : bins) {
    const double l = (static_cast<double>(i) + 0.5) * bin_mm;
    std::printf("%10.3f %8zu %8zu %10.4f %10.4f\n", l, c.first, c.second,
                static_cast<double>(c.second) / static_cast<double>(c.first), m.p_visible(l));
  }
}

}  // namespace

int main(int argc, char** argv) {
  rice::sim::SimParams p;
  double seed = 1, bin_mm = 0.25, pixels_per_mm = 12.0, min_probability = 0.05;
  long long frames = 400, min_bin = 20;
  std::string output, thumbnails, kernels, blend;
  double kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm;
  bool quiet = false;
  std::string shape = "binned", labels = "chain";
  rice_cli::Options cli("rice-visibility [OPTION...]",
                        "Estimates p(v|l), the probability that a kernel of length l is single and wholly in\n"
                        "view (thesis §4.4), as a line fitted to the visible share per length bin (eq. 4.11),\n"
                        "from the simulator (default), from the real-kernel scene composed from photographs of\n"
                        "single kernels (--kernels: a mill's own kernels at its own scale), or from a thumbnail\n"
                        "folder labelled by status (--thumbnails), and writes the model file for ricebatch\n"
                        "visibility-model-file.");
  cli.text("output", "FILE", &output, "write the model to this YAML file")
      .text("thumbnails", "DIR", &thumbnails, "fit from this labelled thumbnail folder instead of the simulator")
      .text("kernels", "DIR", &kernels,
            "fit on the real-kernel scene of these single-kernel photos, one sub-folder per variety (as ricesimsrc "
            "kernels=), instead of the synthetic kernels")
      .real("kernels-pixels-per-mm", "V", &kernels_pixels_per_mm,
            "with --kernels: scale of the photos, photo pixels per mm (the Koklu set's: 26)")
      .text("blend", "SPEC", &blend, "with --kernels: variety shares, e.g. Basmati:1 (default: every variety equally)")
      .real("pixels-per-mm", "V", &pixels_per_mm,
            "scale of the thumbnails, or of the --kernels frames (the chain's; the synthetic scene is at 12)")
      .integer("frames", "N", &frames, "simulated frames")
      .real("seed", "S", &seed, "simulator seed")
      .real("coverage", "V", &p.coverage, "simulated coverage (thesis: 0.042 at 250 kg/h, 0.10 at 650 kg/h)")
      .real("broken-fraction", "V", &p.broken_fraction, "simulated broken share by count")
      .real("head-length", "MM", &p.head_length_mm, "simulated head-kernel length")
      .real("bin-mm", "MM", &bin_mm, "length bin width of the fit")
      .integer("min-bin", "N", &min_bin, "leave out bins with fewer kernels")
      .real("min-probability", "P", &min_probability, "floor of p(v|l) where it is applied")
      .text("labels", "chain|truth", &labels,
            "with the simulator: visible when the library chain measured the kernel as single, at the length it "
            "measured (what ricebatch sees; docs/statistics.md), or when the simulator drew it single (true length)")
      .text("shape", "linear|binned", &shape,
            "binned: the bin shares interpolated, the line outside them (measured better: docs/statistics.md); "
            "linear: the thesis's line alone (eq. 4.11)")
      .flag("quiet", &quiet, "do not print the table of bins");
  bool stop = false;
  if (int rc = cli.parse(argc, argv, 1, nullptr, &stop); rc || stop) return rc;
  if (frames < 1) return cli.error("--frames must be >= 1");
  if (!(min_probability > 0 && min_probability <= 1)) return cli.error("--min-probability must be in (0, 1]");
  if (shape != "linear" && shape != "binned") return cli.error("--shape must be linear or binned");
  if (labels != "chain" && labels != "truth") return cli.error("--labels must be chain or truth");
  if (!thumbnails.empty() && !kernels.empty()) return cli.error("give --thumbnails or --kernels, not both");
  if (!(pixels_per_mm > 0)) return cli.error("--pixels-per-mm must be > 0");
  if (!(kernels_pixels_per_mm > 0)) return cli.error("--kernels-pixels-per-mm must be > 0");
  if (!blend.empty() && kernels.empty()) return cli.error("--blend needs --kernels");
  try {
    std::vector<rice::VisibilitySample> samples;
    std::string source;
    if (!thumbnails.empty()) {
      samples = from_thumbnails(thumbnails, pixels_per_mm);
      source = "thumbnail folder " + thumbnails;
    } else if (!kernels.empty()) {
      rice::sim::RealSceneParams rp;
      rp.frame.pixels_per_mm = pixels_per_mm;
      rp.frame.coverage = p.coverage;
      rp.frame.broken_fraction = p.broken_fraction;
      rp.kernels_pixels_per_mm = kernels_pixels_per_mm;
      rp.blend = blend;
      auto photos = std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(kernels));
      samples = rice_cli::visibility_samples_from_real_scene(photos, rp, static_cast<uint64_t>(seed), frames,
                                                             rice_cli::parse_visibility_labels(labels));
      char buf[400];
      std::snprintf(buf, sizeof buf,
                    "real-kernel scene of %s%s%s, %s labels: seed %.0f, %lld frames, %g px/mm, coverage %g, broken %g",
                    kernels.c_str(), blend.empty() ? "" : " ", blend.c_str(), labels == "chain" ? "chain" : "truth",
                    seed, frames, pixels_per_mm, p.coverage, p.broken_fraction);
      source = buf;
    } else {
      rice::sim::validate(p);
      samples = rice_cli::visibility_samples_from_simulator(p, static_cast<uint64_t>(seed), frames,
                                                            rice_cli::parse_visibility_labels(labels));
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "simulator, %s labels: seed %.0f, %lld frames, coverage %g, broken %g, head %g mm",
                    labels == "chain" ? "chain" : "truth", seed, frames, p.coverage, p.broken_fraction,
                    p.head_length_mm);
      source = buf;
    }
    rice::VisibilityModel m =
        rice::fit_visibility_model(samples, bin_mm, static_cast<size_t>(min_bin),
                                   shape == "binned" ? rice::VisibilityShape::binned : rice::VisibilityShape::linear);
    m.min_probability = min_probability;
    m.coverage = thumbnails.empty() ? p.coverage : 0.0;
    m.source = source;
    if (!quiet) print_bins(samples, bin_mm, m);
    std::printf("p(v|l) = %.5f %+.5f l  (fitted on %zu kernels, %.2f to %.2f mm; %s)\n", m.intercept, m.slope,
                m.kernels, m.fitted_min_mm, m.fitted_max_mm, source.c_str());
    if (!output.empty()) {
      rice::save_visibility_model(output, m);
      std::printf("wrote %s\n", output.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-visibility: %s\n", e.what());
    return 1;
  }
  return 0;
}
