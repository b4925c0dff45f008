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

#include "stats/median.h"
#include "sim/chute_sim.h"
#include "sim/kernel_photos.h"
#include "sim/real_kernel_scene.h"
#include "sim/lens_model.h"
#include "sim/target_render.h"

namespace {

enum class Kind { real, integer, unsigned64, flag, text };

struct Option {
  const char* name;
  const char* metavar;
  Kind kind;
  void* target;
  const char* help;
};

struct Settings {
  rice::sim::SimParams params;
  uint64_t seed = 1;
  long long frames = 10;
  std::string output;
  std::string truth_name = "truth.jsonl";
  std::string raw_name;
  bool help = false;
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

std::vector<Option> make_options(Settings& s) {
  rice::sim::SimParams& p = s.params;
  return {
      {"output", "DIR", Kind::text, &s.output, "output folder, created if missing (required)"},
      {"frames", "N", Kind::integer, &s.frames, "number of frames to write"},
      {"seed", "S", Kind::unsigned64, &s.seed, "random seed: the same seed gives the same frames"},
      {"truth", "FILE", Kind::text, &s.truth_name, "ground-truth JSON Lines file name inside DIR"},
      {"width", "PX", Kind::integer, &p.width, "frame width in pixels"},
      {"height", "PX", Kind::integer, &p.height, "frame height in pixels"},
      {"pixels-per-mm", "V", Kind::real, &p.pixels_per_mm, "image scale"},
      {"broken-fraction", "V", Kind::real, &p.broken_fraction,
       "share of kernels that are broken, by count, in [0, 1]"},
      {"coverage", "V", Kind::real, &p.coverage,
       "share of the frame covered by kernels, in [0, 0.9]"},
      {"head-length", "MM", Kind::real, &p.head_length_mm, "mean head-kernel (Feret) length"},
      {"head-length-sd", "MM", Kind::real, &p.head_length_sd_mm,
       "standard deviation of the head-kernel length"},
      {"head-width", "MM", Kind::real, &p.head_width_mm, "mean kernel width"},
      {"head-width-sd", "MM", Kind::real, &p.head_width_sd_mm,
       "standard deviation of the kernel width"},
      {"broken-min-fraction", "V", Kind::real, &p.broken_min_fraction,
       "shortest broken fragment, as a share of --head-length"},
      {"broken-max-fraction", "V", Kind::real, &p.broken_max_fraction,
       "broken fragments are shorter than this share of --head-length (at most 0.8)"},
      {"illumination-gradient", "V", Kind::real, &p.illumination_gradient,
       "relative light fall-off from the centre to the corners, in [0, 1]"},
      {"dust", "V", Kind::real, &p.dust, "dust specks per 10,000 pixels"},
      {"noise", "V", Kind::real, &p.noise, "sensor noise, grey-level standard deviation"},
      {"background-level", "N", Kind::integer, &p.background_level,
       "background grey level, 0..255"},
      {"kernel-level", "N", Kind::integer, &p.kernel_level,
       "kernel body grey level at full illumination, above the background"},
      {"rim-level", "N", Kind::integer, &p.rim_level,
       "grey level of the brighter kernel rim at full illumination"},
      {"tumbling-fraction", "V", Kind::real, &p.tumbling_fraction,
       "share of kernels tilted out of the glass plane (0 to 90 degrees) and seen foreshortened, in [0, 1] "
       "(thesis §4.3: 0.02)"},
      {"max-tilt-deg", "DEG", Kind::real, &p.max_tilt_deg, "largest tilt of a tumbling kernel, in [0, 90] degrees"},
      {"supersample", "N", Kind::integer, &p.supersample,
       "anti-aliasing factor: kernels are drawn at N x N subpixels per pixel, 1..16"},
      {"raw", "FILE", Kind::text, &s.raw_name,
       "also write every frame into DIR/FILE as raw Mono8, rows unpadded, frames back to back"},
      {"truth-mask", nullptr, Kind::flag, &p.render_truth_mask,
       "also write mask_%05d.png: 255 where kernels cover at least half a pixel"},
      {"lens", "PRESET", Kind::text, &s.lens,
       "camera lens: none, 8mm or 16mm (Table 3.2; lib/sim/lens_model.h); kernels are placed on the plane in mm"},
      {"focal-px", "PX", Kind::real, &s.focal_px, "lens focal length in pixels (overrides the preset's)"},
      {"k1", "V", Kind::real, &s.k1, "radial distortion k1 (eq. 2.8; overrides the preset's)"},
      {"k2", "V", Kind::real, &s.k2, "radial distortion k2"},
      {"k3", "V", Kind::real, &s.k3, "radial distortion k3"},
      {"p1", "V", Kind::real, &s.p1, "tangential distortion p1"},
      {"p2", "V", Kind::real, &s.p2, "tangential distortion p2"},
      {"tilt-x-deg", "DEG", Kind::real, &s.tilt_x_deg, "tilt of the chute plane about the image x axis"},
      {"tilt-y-deg", "DEG", Kind::real, &s.tilt_y_deg, "tilt of the chute plane about the image y axis"},
      {"target", nullptr, Kind::flag, &s.target,
       "write one image of the dot-grid calibration target (§3.1.1) as DIR/--target-name instead of rice frames, "
       "and its dots' truth (column, row, x_mm, y_mm, u, v) as --truth"},
      {"target-name", "FILE", Kind::text, &s.target_name, "file name of the target image inside DIR"},
      {"pitch-mm", "MM", Kind::real, &s.target_params.pitch_mm, "target: dot pitch"},
      {"dot-diameter-mm", "MM", Kind::real, &s.target_params.dot_diameter_mm, "target: dot diameter"},
      {"rotation-deg", "DEG", Kind::real, &s.target_params.rotation_deg, "target: rotation of its rows from x"},
      {"offset-x-mm", "MM", Kind::real, &s.offset_x_mm, "target: plane x of its dot (0, 0)"},
      {"offset-y-mm", "MM", Kind::real, &s.offset_y_mm, "target: plane y of its dot (0, 0)"},
      {"target-width-mm", "MM", Kind::real, &s.target_width_mm, "target: printed width, 0 = larger than the view"},
      {"target-height-mm", "MM", Kind::real, &s.target_height_mm, "target: printed height, 0 = larger than the view"},
      {"missing-dots", "N", Kind::integer, &s.target_params.missing_dots, "target: dots left out at random"},
      {"target-dust", "V", Kind::real, &s.target_params.dust, "target: dark specks (3..40 px) per 10,000 pixels"},
      {"target-noise", "V", Kind::real, &s.target_params.noise, "target: grey-level noise standard deviation"},
      {"bit-depth", "N", Kind::integer, &s.target_params.bit_depth, "target: 8 or 16 bits per pixel"},
      {"kernels", "DIR", Kind::text, &s.kernels,
       "compose the frames from real single-kernel photos (dark background) instead of synthetic kernels: DIR holds "
       "one sub-folder of photos per variety (e.g. data/koklu) or is one variety's folder; the truth adds variety "
       "and parent_length_mm (docs/real-kernels.md)"},
      {"kernels-pixels-per-mm", "V", Kind::real, &s.kernels_pixels_per_mm,
       "--kernels: scale of the photos, photo pixels per mm (the Koklu set's estimate, docs/real-kernels.md)"},
      {"blend", "SPEC", Kind::text, &s.blend,
       "--kernels: shares of the varieties, e.g. Basmati:0.5,Karacadag:0.5 (default: all equally)"},
      {"list-kernels", nullptr, Kind::flag, &s.list_kernels,
       "--kernels: print per variety the photos used and skipped and the median truth length, width and area "
       "in mm, then exit (no --output needed)"},
      {"help", nullptr, Kind::flag, &s.help, "show this help and exit"},
  };
}

std::string default_text(const Option& o) {
  char buffer[64];
  switch (o.kind) {
    case Kind::real:
      if (std::isnan(*static_cast<double*>(o.target))) return "";
      std::snprintf(buffer, sizeof buffer, "%g", *static_cast<double*>(o.target));
      break;
    case Kind::integer:
      if (std::strcmp(o.name, "frames") == 0) {
        std::snprintf(buffer, sizeof buffer, "%lld", *static_cast<long long*>(o.target));
      } else {
        std::snprintf(buffer, sizeof buffer, "%d", *static_cast<int*>(o.target));
      }
      break;
    case Kind::unsigned64:
      std::snprintf(buffer, sizeof buffer, "%" PRIu64, *static_cast<uint64_t*>(o.target));
      break;
    case Kind::text: return *static_cast<std::string*>(o.target);
    case Kind::flag: return "";
  }
  return buffer;
}

void print_help(const std::vector<Option>& options) {
  std::printf(
      "Usage: rice-sim --output DIR [OPTION...]\n"
      "Writes simulated frames of rice kernels sliding down a glass chute under a\n"
      "dark-field strobe (bright kernels on a dark background) as DIR/frame_%%05d.png,\n"
      "and their ground truth as JSON Lines, one line per kernel at least partly in\n"
      "view: frame, id, length_mm (Feret), width_mm, area_mm2, broken, status\n"
      "(single, touching or edge), x and y (centroid, pixels), angle_rad, tilt_rad\n"
      "(tumbling, 0 when flat; the lengths are those of the kernel lying flat).\n"
      "With --kernels DIR the kernels are real photographed ones (their truth from\n"
      "each photo's mask at photo resolution), and each line adds variety and\n"
      "parent_length_mm (the whole kernel's length for a broken piece, else 0).\n\n"
      "Options (--name VALUE or --name=VALUE):\n");
  for (const auto& o : options) {
    std::string left = std::string("  --") + o.name;
    if (o.metavar) left += std::string(" ") + o.metavar;
    const std::string def = default_text(o);
    std::printf("%-30s %s", left.c_str(), o.help);
    if (!def.empty()) std::printf(" [%s]", def.c_str());
    std::printf("\n");
  }
}

bool parse_value(const Option& o, const std::string& text, std::string& error) {
  errno = 0;
  char* end = nullptr;
  const char* begin = text.c_str();
  switch (o.kind) {
    case Kind::real: {
      const double v = std::strtod(begin, &end);
      if (text.empty() || *end != '\0' || errno == ERANGE) break;
      *static_cast<double*>(o.target) = v;
      return true;
    }
    case Kind::integer: {
      const long long v = std::strtoll(begin, &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE) break;
      if (std::strcmp(o.name, "frames") == 0) {
        *static_cast<long long*>(o.target) = v;
      } else {
        if (v < -2147483647LL || v > 2147483647LL) break;
        *static_cast<int*>(o.target) = static_cast<int>(v);
      }
      return true;
    }
    case Kind::unsigned64: {
      if (!text.empty() && text[0] == '-') break;
      const unsigned long long v = std::strtoull(begin, &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE) break;
      *static_cast<uint64_t*>(o.target) = v;
      return true;
    }
    case Kind::text:
      if (text.empty()) break;
      *static_cast<std::string*>(o.target) = text;
      return true;
    case Kind::flag: return true;
  }
  error = std::string("--") + o.name + ": '" + text + "' is not a valid " +
          (o.kind == Kind::real   ? "number"
           : o.kind == Kind::text ? "value"
                                  : "integer");
  return false;
}

bool parse_args(int argc, char** argv, Settings& settings, std::string& error) {
  const std::vector<Option> options = make_options(settings);
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h") arg = "--help";
    if (arg == "-o") arg = "--output";
    if (arg == "-n") arg = "--frames";
    if (arg.rfind("--", 0) != 0) {
      error = "unexpected argument '" + arg + "'";
      return false;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_value = false;
    const size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    const Option* option = nullptr;
    for (const auto& o : options) {
      if (name == o.name) option = &o;
    }
    if (!option) {
      error = "unknown option '--" + name + "' (see --help)";
      return false;
    }
    if (option->kind == Kind::flag) {
      if (has_value) {
        error = "--" + name + " takes no value";
        return false;
      }
      *static_cast<bool*>(option->target) = true;
      continue;
    }
    if (!has_value) {
      if (i + 1 >= argc) {
        error = "--" + name + " needs a value";
        return false;
      }
      value = argv[++i];
    }
    if (!parse_value(*option, value, error)) return false;
  }
  return true;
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
  std::string error;
  if (!parse_args(argc, argv, settings, error)) return fail(error, 2);
  if (settings.help) {
    Settings defaults;
    print_help(make_options(defaults));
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
