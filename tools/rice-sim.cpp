// rice-sim: writes simulated chute frames (frame_%05d.png) and their ground
// truth as JSON Lines, one line per kernel in view.

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sim/chute_sim.h"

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
};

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
      {"help", nullptr, Kind::flag, &s.help, "show this help and exit"},
  };
}

std::string default_text(const Option& o) {
  char buffer[64];
  switch (o.kind) {
    case Kind::real:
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
      "(tumbling, 0 when flat; the lengths are those of the kernel lying flat).\n\n"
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
void write_truth_line(std::FILE* out, uint64_t frame, const rice::sim::KernelTruth& k) {
  std::fprintf(out,
               "{\"frame\":%" PRIu64
               ",\"id\":%d,\"length_mm\":%.6g,\"width_mm\":%.6g,\"area_mm2\":%.6g,"
               "\"broken\":%s,\"status\":\"%s\",\"x\":%.4f,\"y\":%.4f,\"angle_rad\":%.6g,\"tilt_rad\":%.6g}\n",
               frame, k.id, k.length_mm, k.width_mm, k.area_mm2, k.broken ? "true" : "false",
               rice::sim::to_string(k.status), k.centroid_px.x, k.centroid_px.y, k.angle_rad, k.tilt_rad);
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
    rice::sim::validate(settings.params);
  } catch (const std::invalid_argument& e) {
    return fail(option_for_message(e.what()) + e.what(), 2);
  }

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

  rice::sim::ChuteSimulator simulator(settings.params, settings.seed);
  uint64_t kernels = 0;
  uint64_t broken = 0;
  for (long long n = 0; n < settings.frames; ++n) {
    const rice::sim::SimFrame frame = simulator.next_frame();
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
      write_truth_line(truth, frame.index, k);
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
