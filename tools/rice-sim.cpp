// rice-sim: writes simulated chute frames (frame_%05d.png) and their ground
// truth as JSON Lines, one line per kernel in view.

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "common/cli.h"
#include "stats/median.h"
#include "sim/chute_sim.h"
#include "sim/kernel_photos.h"
#include "sim/real_kernel_scene.h"
#include "sim/lens_model.h"
#include "sim/target_render.h"

namespace {

struct Settings {
  rice::sim::SimParams params;
  uint64_t seed = 1;
  long long frames = 10;
  std::string output;
  std::string truth_name = "truth.jsonl";
  std::string raw_name;
  // Lens (lens_model.h): a preset, then any coefficient given overrides it (NaN: not given).
  std::string lens = "none";
  double focal_px = NAN, k1 = NAN, k2 = NAN, k3 = NAN, p1 = NAN, p2 = NAN, tilt_x_deg = NAN, tilt_y_deg = NAN;
  // Calibration target (target_render.h) instead of rice frames.
  bool target = false;
  std::string target_name = "target.png";
  rice::sim::TargetRenderParams target_params;
  double offset_x_mm = 0.0, offset_y_mm = 0.0, target_width_mm = 0.0, target_height_mm = 0.0;
  // Real-kernel scene (real_kernel_scene.h) instead of the synthetic kernels.
  std::string kernels;
  double kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm;
  std::string blend;
  bool kernels_overlap = false;  // RealSceneParams::monolayer off
  bool list_kernels = false;
};

// The lens of the settings: the preset at --pixels-per-mm, then the coefficients given.
rice::sim::LensParams lens_of(const Settings& s) {
  rice::sim::LensParams l = rice::sim::lens_preset(s.lens, s.params.pixels_per_mm);
  auto take = [](double given, double& field) {
    if (!std::isnan(given)) field = given;
  };
  take(s.focal_px, l.focal_px);
  take(s.k1, l.k1);
  take(s.k2, l.k2);
  take(s.k3, l.k3);
  take(s.p1, l.p1);
  take(s.p2, l.p2);
  take(s.tilt_x_deg, l.tilt_x_deg);
  take(s.tilt_y_deg, l.tilt_y_deg);
  return l;
}

const char* kUsage = "rice-sim [OPTION...] --output DIR";
const char* kDescription =
    "Writes simulated frames of rice kernels sliding down a glass chute under a\n"
    "dark-field strobe (bright kernels on a dark background) as DIR/frame_%05d.png,\n"
    "and their ground truth as JSON Lines, one line per kernel at least partly in\n"
    "view: frame, id, length_mm (Feret), width_mm, area_mm2, broken, status\n"
    "(single, touching or edge), x and y (centroid, pixels), angle_rad, tilt_rad\n"
    "(tumbling, 0 when flat; the lengths are those of the kernel lying flat).\n"
    "With --kernels DIR the kernels are real photographed ones (their truth from\n"
    "each photo's mask at photo resolution), and each line adds variety and\n"
    "parent_length_mm (the whole kernel's length for a broken piece, else 0).\n"
    "-o and -n are short for --output and --frames.";

// The options, each writing its field of s.
void add_options(rice_cli::Options& options, Settings& s) {
  rice::sim::SimParams& p = s.params;
  options.text("output", "DIR", &s.output, "output folder, created if missing (required)")
      .refuse_empty()
      .integer("frames", "N", &s.frames, "number of frames to write")
      .unsigned64("seed", "S", &s.seed, "random seed: the same seed gives the same frames")
      .text("truth", "FILE", &s.truth_name, "ground-truth JSON Lines file name inside DIR")
      .refuse_empty()
      .integer("width", "PX", &p.width, "frame width in pixels")
      .integer("height", "PX", &p.height, "frame height in pixels")
      .real("pixels-per-mm", "V", &p.pixels_per_mm, "image scale")
      .real("broken-fraction", "V", &p.broken_fraction, "share of kernels that are broken, by count, in [0, 1]")
      .real("coverage", "V", &p.coverage, "share of the frame covered by kernels, in [0, 0.9]")
      .real("head-length", "MM", &p.head_length_mm, "mean head-kernel (Feret) length")
      .real("head-length-sd", "MM", &p.head_length_sd_mm, "standard deviation of the head-kernel length")
      .real("head-width", "MM", &p.head_width_mm, "mean kernel width")
      .real("head-width-sd", "MM", &p.head_width_sd_mm, "standard deviation of the kernel width")
      .real("broken-min-fraction", "V", &p.broken_min_fraction, "shortest broken fragment, as a share of --head-length")
      .real("broken-max-fraction", "V", &p.broken_max_fraction,
            "broken fragments are shorter than this share of --head-length (at most 0.8)")
      .real("illumination-gradient", "V", &p.illumination_gradient,
            "relative light fall-off from the centre to the corners, in [0, 1]")
      .real("dust", "V", &p.dust, "dust specks per 10,000 pixels")
      .real("noise", "V", &p.noise, "sensor noise, grey-level standard deviation")
      .integer("background-level", "N", &p.background_level, "background grey level, 0..255")
      .integer("kernel-level", "N", &p.kernel_level,
               "kernel body grey level at full illumination, above the background")
      .integer("rim-level", "N", &p.rim_level, "grey level of the brighter kernel rim at full illumination")
      .real("tumbling-fraction", "V", &p.tumbling_fraction,
            "share of kernels tilted out of the glass plane (0 to 90 degrees) and seen foreshortened, in [0, 1] "
            "(thesis §4.3: 0.02)")
      .real("max-tilt-deg", "DEG", &p.max_tilt_deg, "largest tilt of a tumbling kernel, in [0, 90] degrees")
      .integer("supersample", "N", &p.supersample,
               "anti-aliasing factor: kernels are drawn at N x N subpixels per pixel, 1..16")
      .text("raw", "FILE", &s.raw_name,
            "also write every frame into DIR/FILE as raw Mono8, rows unpadded, frames back to back")
      .refuse_empty()
      .flag("truth-mask", &p.render_truth_mask,
            "also write mask_%05d.png: 255 where kernels cover at least half a pixel")
      .text("lens", "PRESET", &s.lens,
            "camera lens: none, 8mm or 16mm (Table 3.2; lib/sim/lens_model.h); kernels are placed on the plane in mm")
      .refuse_empty()
      .real("focal-px", "PX", &s.focal_px, "lens focal length in pixels (overrides the preset's)")
      .real("k1", "V", &s.k1, "radial distortion k1 (eq. 2.8; overrides the preset's)")
      .real("k2", "V", &s.k2, "radial distortion k2")
      .real("k3", "V", &s.k3, "radial distortion k3")
      .real("p1", "V", &s.p1, "tangential distortion p1")
      .real("p2", "V", &s.p2, "tangential distortion p2")
      .real("tilt-x-deg", "DEG", &s.tilt_x_deg, "tilt of the chute plane about the image x axis")
      .real("tilt-y-deg", "DEG", &s.tilt_y_deg, "tilt of the chute plane about the image y axis")
      .flag("target", &s.target,
            "write one image of the dot-grid calibration target (§3.1.1) as DIR/--target-name instead of rice frames, "
            "and its dots' truth (column, row, x_mm, y_mm, u, v) as --truth")
      .text("target-name", "FILE", &s.target_name, "file name of the target image inside DIR")
      .refuse_empty()
      .real("pitch-mm", "MM", &s.target_params.pitch_mm, "target: dot pitch")
      .real("dot-diameter-mm", "MM", &s.target_params.dot_diameter_mm, "target: dot diameter")
      .real("rotation-deg", "DEG", &s.target_params.rotation_deg, "target: rotation of its rows from x")
      .real("offset-x-mm", "MM", &s.offset_x_mm, "target: plane x of its dot (0, 0)")
      .real("offset-y-mm", "MM", &s.offset_y_mm, "target: plane y of its dot (0, 0)")
      .real("target-width-mm", "MM", &s.target_width_mm, "target: printed width, 0 = larger than the view")
      .real("target-height-mm", "MM", &s.target_height_mm, "target: printed height, 0 = larger than the view")
      .integer("missing-dots", "N", &s.target_params.missing_dots, "target: dots left out at random")
      .real("target-dust", "V", &s.target_params.dust, "target: dark specks (3..40 px) per 10,000 pixels")
      .real("target-noise", "V", &s.target_params.noise, "target: grey-level noise standard deviation")
      .integer("bit-depth", "N", &s.target_params.bit_depth, "target: 8 or 16 bits per pixel")
      .text(
          "kernels", "DIR", &s.kernels,
          "compose the frames from real single-kernel photos (dark background) instead of synthetic kernels: DIR holds "
          "one sub-folder of photos per variety (e.g. data/koklu) or is one variety's folder; the truth adds variety "
          "and parent_length_mm (docs/real-kernels.md)")
      .refuse_empty()
      .real("kernels-pixels-per-mm", "V", &s.kernels_pixels_per_mm,
            "--kernels: scale of the photos, photo pixels per mm (the Koklu set's estimate, docs/real-kernels.md)")
      .text("blend", "SPEC", &s.blend,
            "--kernels: shares of the varieties, e.g. Basmati:0.5,Karacadag:0.5 (default: all equally)")
      .refuse_empty()
      .flag("kernels-overlap", &s.kernels_overlap,
            "--kernels: place kernels independently, drawn over each other where they fall (the first scene), instead "
            "of in one layer, touching but never overlapping (docs/real-kernels.md)")
      .flag("list-kernels", &s.list_kernels,
            "--kernels: print per variety the photos used and skipped and the median truth length, width and area "
            "in mm, then exit (no --output needed)");
}

// JSON string of a fixed, known set of characters (status names): no escaping needed.
// varieties: the real-kernel scene's, whose truth adds variety and parent_length_mm.
void write_truth_line(std::FILE* out, uint64_t frame, const rice::sim::KernelTruth& k,
                      const std::vector<std::string>* varieties) {
  std::fprintf(out,
               "{\"frame\":%" PRIu64
               ",\"id\":%d,\"length_mm\":%.6g,\"width_mm\":%.6g,\"area_mm2\":%.6g,"
               "\"broken\":%s,\"status\":\"%s\",\"x\":%.4f,\"y\":%.4f,\"angle_rad\":%.6g,\"tilt_rad\":%.6g",
               frame, k.id, k.length_mm, k.width_mm, k.area_mm2, k.broken ? "true" : "false",
               rice::sim::to_string(k.status), k.centroid_px.x, k.centroid_px.y, k.angle_rad, k.tilt_rad);
  if (varieties && k.variety >= 0 && k.variety < static_cast<int>(varieties->size())) {
    // Variety names are folder names: escape the two JSON specials.
    std::string name;
    for (char c : (*varieties)[static_cast<size_t>(k.variety)]) {
      if (c == '"' || c == '\\') name += '\\';
      name += c;
    }
    std::fprintf(out, ",\"variety\":\"%s\",\"parent_length_mm\":%.6g", name.c_str(), k.parent_length_mm);
  }
  std::fputs("}\n", out);
}

// --list-kernels: what the photo set gives, per variety.
int list_kernels(const rice::sim::KernelPhotoSet& set, double kernels_pixels_per_mm) {
  const double k = kernels_pixels_per_mm;
  std::printf("rice-sim: %s at %g photo px/mm (truth: Feret length and caliper width of the mask's smooth outline, "
              "definition A; B = grey iso-contour at half contrast)\n",
              set.folder.c_str(), k);
  std::printf("%-12s %6s %7s %10s %9s %9s %10s %12s %12s\n", "variety", "used", "skipped", "length_px", "length_mm",
              "width_mm", "area_mm2", "B-A_len_mm", "|B-A|_p90_mm");
  for (size_t v = 0; v < set.varieties.size(); ++v) {
    std::vector<double> length_px, width, area, diff, abs_diff;
    for (const auto& kernel : set.kernels) {
      if (kernel.variety != static_cast<int>(v)) continue;
      length_px.push_back(kernel.truth.length_px);
      width.push_back(kernel.truth.width_px / k);
      area.push_back(kernel.truth.area_px / (k * k));
      diff.push_back((kernel.half_contrast_length_px - kernel.truth.length_px) / k);
      abs_diff.push_back(std::fabs(diff.back()));
    }
    size_t skipped = 0;
    const std::string prefix = (std::filesystem::path(set.folder) / set.varieties[v]).string();
    for (const auto& s : set.skipped) {
      if (s.file.rfind(prefix, 0) == 0 || set.varieties.size() == 1) ++skipped;
    }
    std::sort(abs_diff.begin(), abs_diff.end());
    const double p90 = abs_diff.empty() ? NAN : abs_diff[std::min(abs_diff.size() - 1, abs_diff.size() * 9 / 10)];
    std::printf("%-12s %6zu %7zu %10.2f %9.3f %9.3f %10.3f %12.4f %12.4f\n", set.varieties[v].c_str(), length_px.size(),
                skipped, rice::median_of(length_px), rice::median_of(length_px) / k, rice::median_of(width),
                rice::median_of(area), rice::median_of(diff), p90);
  }
  std::map<std::string, int> reasons;
  for (const auto& s : set.skipped) reasons[s.reason]++;
  for (const auto& [reason, count] : reasons) std::printf("skipped: %d photo(s): %s\n", count, reason.c_str());
  return 0;
}

// "--coverage: " for a library message naming SimParams.coverage.
std::string option_for_message(const std::string& message) {
  const std::string prefix = "SimParams.";
  const size_t at = message.find(prefix);
  if (at == std::string::npos) return "invalid parameter: ";
  const size_t begin = at + prefix.size();
  std::string field = message.substr(begin, message.find(' ', begin) - begin);
  const std::string unit = "_mm";
  if (field.size() > unit.size() &&
      field.compare(field.size() - unit.size(), unit.size(), unit) == 0) {
    field.resize(field.size() - unit.size());
  }
  for (char& c : field) {
    if (c == '_') c = '-';
  }
  return "--" + field + ": ";
}

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rice-sim: %s\n", message.c_str());
  return code;
}

// --target: one image of the calibration target and the truth of its dots.
int write_target(Settings& settings) {
  rice::sim::TargetRenderParams& t = settings.target_params;
  t.width = settings.params.width;
  t.height = settings.params.height;
  t.lens = settings.params.lens;
  t.offset_mm = {settings.offset_x_mm, settings.offset_y_mm};
  t.target_size_mm = {settings.target_width_mm, settings.target_height_mm};
  rice::sim::RenderedTarget target;
  try {
    target = rice::sim::render_target(t, settings.seed);
  } catch (const std::invalid_argument& e) {
    return fail(e.what(), 2);
  }
  namespace fs = std::filesystem;
  const fs::path folder(settings.output);
  std::error_code ec;
  fs::create_directories(folder, ec);
  const fs::path image_path = folder / settings.target_name;
  bool written = false;
  try {
    written = cv::imwrite(image_path.string(), target.image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) return fail("cannot write '" + image_path.string() + "'", 1);
  const fs::path truth_path = folder / settings.truth_name;
  std::FILE* truth = std::fopen(truth_path.c_str(), "w");
  if (!truth) return fail("cannot write '" + truth_path.string() + "': " + std::strerror(errno), 1);
  for (const auto& d : target.dots)
    std::fprintf(truth,
                 "{\"column\":%d,\"row\":%d,\"x_mm\":%.6f,\"y_mm\":%.6f,\"u\":%.4f,\"v\":%.4f,\"complete\":%s}\n",
                 d.lattice.x, d.lattice.y, d.plane_mm.x, d.plane_mm.y, d.image_px.x, d.image_px.y,
                 d.complete ? "true" : "false");
  if (std::fclose(truth) != 0) return fail("cannot write '" + truth_path.string() + "'", 1);
  std::printf("rice-sim: wrote the target (%zu dots, lens %s) to %s\n", target.dots.size(), settings.lens.c_str(),
              image_path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  rice_cli::Options options(kUsage, kDescription);
  add_options(options, settings);
  options.caller_prints_help();
  // The short forms -o and -n.
  std::vector<std::string> words(argv, argv + argc);
  for (std::string& w : words) w = w == "-o" ? "--output" : w == "-n" ? "--frames" : w;
  std::vector<char*> args;
  for (std::string& w : words) args.push_back(w.data());
  bool stop = false;
  if (const int rc = options.parse(static_cast<int>(args.size()), args.data(), 1, nullptr, &stop); rc != 0) return rc;
  if (stop) {  // the defaults, whatever came before --help
    Settings defaults;
    rice_cli::Options help(kUsage, kDescription);
    add_options(help, defaults);
    help.print_help();
    return 0;
  }
  std::shared_ptr<rice::sim::KernelPhotoSet> photos;
  if (!settings.kernels.empty()) {
    try {
      photos = std::make_shared<rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(settings.kernels));
    } catch (const std::exception& e) {
      return fail(std::string("--kernels: ") + e.what(), 1);
    }
    if (settings.list_kernels) return list_kernels(*photos, settings.kernels_pixels_per_mm);
  } else if (settings.list_kernels) {
    return fail("--list-kernels needs --kernels DIR", 2);
  }
  if (settings.output.empty()) return fail("--output DIR is required (see --help)", 2);
  if (settings.frames < 1 || settings.frames > 100000) {
    return fail("--frames must be in [1, 100000]", 2);
  }
  if (settings.truth_name.find('/') != std::string::npos) {
    return fail("--truth must be a file name, without a folder", 2);
  }
  if (settings.raw_name.find('/') != std::string::npos) {
    return fail("--raw must be a file name, without a folder", 2);
  }
  try {
    settings.params.lens = lens_of(settings);
  } catch (const std::invalid_argument& e) {
    return fail(std::string("--lens: ") + e.what(), 2);
  }
  try {
    rice::sim::validate(settings.params);
  } catch (const std::invalid_argument& e) {
    return fail(option_for_message(e.what()) + e.what(), 2);
  }
  if (settings.target) return write_target(settings);

  namespace fs = std::filesystem;
  const fs::path folder(settings.output);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    return fail("cannot create output folder '" + settings.output +
                    "': " + (ec ? ec.message() : std::string("not a folder")),
                1);
  }
  const fs::path truth_path = folder / settings.truth_name;
  std::FILE* truth = std::fopen(truth_path.c_str(), "w");
  if (!truth) {
    return fail("cannot write '" + truth_path.string() + "': " + std::strerror(errno), 1);
  }

  std::FILE* raw = nullptr;
  if (!settings.raw_name.empty()) {
    const fs::path raw_path = folder / settings.raw_name;
    raw = std::fopen(raw_path.c_str(), "wb");
    if (!raw) {
      std::fclose(truth);
      return fail("cannot write '" + raw_path.string() + "': " + std::strerror(errno), 1);
    }
  }

  std::function<rice::sim::SimFrame()> next_frame;
  std::unique_ptr<rice::sim::ChuteSimulator> simulator;
  std::unique_ptr<rice::sim::RealKernelScene> scene;
  const std::vector<std::string>* varieties = nullptr;
  if (photos) {
    rice::sim::RealSceneParams scene_params;
    scene_params.frame = settings.params;
    scene_params.kernels_pixels_per_mm = settings.kernels_pixels_per_mm;
    scene_params.blend = settings.blend;
    scene_params.monolayer = !settings.kernels_overlap;
    try {
      scene = std::make_unique<rice::sim::RealKernelScene>(photos, scene_params, settings.seed);
    } catch (const std::invalid_argument& e) {
      std::fclose(truth);
      if (raw) std::fclose(raw);
      return fail(std::string("--kernels: ") + e.what(), 2);
    }
    varieties = &scene->varieties();
    next_frame = [&] { return scene->next_frame(); };
  } else {
    simulator = std::make_unique<rice::sim::ChuteSimulator>(settings.params, settings.seed);
    next_frame = [&] { return simulator->next_frame(); };
  }
  uint64_t kernels = 0;
  uint64_t broken = 0;
  for (long long n = 0; n < settings.frames; ++n) {
    const rice::sim::SimFrame frame = next_frame();
    char name[64];
    std::snprintf(name, sizeof name, "frame_%05" PRIu64 ".png", frame.index);
    const fs::path image_path = folder / name;
    bool written = false;
    try {
      written = cv::imwrite(image_path.string(), frame.image);
      if (written && settings.params.render_truth_mask) {
        std::snprintf(name, sizeof name, "mask_%05" PRIu64 ".png", frame.index);
        written = cv::imwrite((folder / name).string(), frame.truth_mask);
      }
    } catch (const cv::Exception&) {
      written = false;
    }
    for (int y = 0; written && raw && y < frame.image.rows; ++y)
      written = std::fwrite(frame.image.ptr(y), 1, frame.image.cols, raw) == static_cast<size_t>(frame.image.cols);
    if (!written) {
      std::fclose(truth);
      if (raw) std::fclose(raw);
      return fail("cannot write images into '" + settings.output + "'", 1);
    }
    for (const auto& k : frame.kernels) {
      write_truth_line(truth, frame.index, k, varieties);
      ++kernels;
      if (k.broken) ++broken;
    }
  }
  if (raw && std::fclose(raw) != 0) {
    std::fclose(truth);
    return fail("cannot write '" + settings.raw_name + "': " + std::strerror(errno), 1);
  }
  if (std::fclose(truth) != 0) {
    return fail("cannot write '" + truth_path.string() + "': " + std::strerror(errno), 1);
  }
  std::printf("rice-sim: wrote %lld frame(s), %" PRIu64 " kernels (%" PRIu64 " broken) to %s\n",
              settings.frames, kernels, broken, settings.output.c_str());
  return 0;
}
