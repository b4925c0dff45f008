// rice-fake-camera: a GigE Vision camera for tests and demonstrations, built on
// Aravis's own fake device (ArvGvFakeCamera). It listens on one address (by
// default 127.0.0.1) and serves simulated chute frames, or the frames of a
// folder of PNG files, in a loop, as Mono8 or Mono16, at a fixed frame rate.
//
//   rice-fake-camera --frames 50 --truth truth.jsonl &
//   gst-launch-1.0 aravissrc camera-name=127.0.0.1 ! video/x-raw,format=GRAY8,width=1360,height=1024 ! ...
//
// Clients open it by address (camera-name=127.0.0.1): no discovery broadcast
// is needed. The frames served are a cycle of --frames frames; any run of k
// whole cycles of consecutive frames therefore holds every frame of the cycle
// exactly k times, which is what lets a test compare a batch with the truth
// written by --truth whatever frame the client started on.
#include <arv.h>
#include <glib-unix.h>

#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/cli.h"
#include "common/frame_hash.h"
#include "sim/chute_sim.h"

namespace {

struct Settings {
  std::string address = "127.0.0.1";
  std::string serial = "RICE01";
  long long width = 1360;  // §3.3.3: the thesis's 1360 x 1024 sensor
  long long height = 1024;
  double fps = 20.0;  // the chute camera's frame rate
  std::string pixel_format = "mono8";
  long long significant_bits = 16;
  long long frames = 100;
  long long seed = 1;
  double broken_fraction = 0.10;
  double coverage = 0.05;
  double pixels_per_mm = 12.0;
  std::string png_folder;
  std::string png_pattern = "frame_%05d.png";
  std::string truth_file;
  std::string ready_file;
  double timeout_s = 0.0;
};

// What the fill callback serves: the cycle of frames, in the served format.
struct FrameCycle {
  std::vector<cv::Mat> frames;  // CV_8UC1 (mono8) or CV_16UC1 (mono16)
  std::atomic<uint64_t> served{0};
  std::atomic<bool> warned_format{false};
  std::atomic<bool> warned_size{false};
};

// Called by Aravis's streaming thread once per frame: copies the next frame of
// the cycle into the buffer, cropped or padded with black to the region the
// client set, in the pixel format the client set.
void fill_frame(ArvBuffer* buffer, void* data, guint32 /*exposure_time_us*/, guint32 /*gain*/,
                ArvPixelFormat pixel_format) {
  auto* cycle = static_cast<FrameCycle*>(data);
  if (!buffer || cycle->frames.empty()) return;
  gint x = 0, y = 0, width = 0, height = 0;
  arv_buffer_get_image_region(buffer, &x, &y, &width, &height);
  size_t size = 0;
  auto* dst = static_cast<guint8*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
  if (!dst || width <= 0 || height <= 0) return;
  int type = -1;
  if (pixel_format == ARV_PIXEL_FORMAT_MONO_8) type = CV_8UC1;
  if (pixel_format == ARV_PIXEL_FORMAT_MONO_16) type = CV_16UC1;
  if (pixel_format == ARV_PIXEL_FORMAT_RGB_8_PACKED) type = CV_8UC3;
  const cv::Mat& src = cycle->frames[cycle->served.fetch_add(1) % cycle->frames.size()];
  if (type < 0) {
    if (!cycle->warned_format.exchange(true))
      std::fprintf(stderr,
                   "rice-fake-camera: the client chose pixel format 0x%08x; this camera serves Mono8, "
                   "Mono16 and RGB8 only: frames left black\n",
                   (unsigned)pixel_format);
    return;
  }
  cv::Mat out(height, width, type, dst);
  out.setTo(0);
  const cv::Rect region = cv::Rect(x, y, width, height) & cv::Rect(0, 0, src.cols, src.rows);
  if (region.area() == 0) return;
  if ((region.width != width || region.height != height) && !cycle->warned_size.exchange(true))
    std::fprintf(stderr,
                 "rice-fake-camera: the client asked for %dx%d at (%d, %d); the frames are %dx%d: "
                 "the rest is black\n",
                 width, height, x, y, src.cols, src.rows);
  cv::Mat part = src(region);
  cv::Mat target = out(cv::Rect(region.x - x, region.y - y, region.width, region.height));
  if (part.type() == type) {
    part.copyTo(target);
  } else if (type == CV_8UC3) {  // a colour camera looking at the same scene
    cv::Mat grey8;
    part.convertTo(grey8, CV_8U, part.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    cv::cvtColor(grey8, target, cv::COLOR_GRAY2RGB);
  } else if (type == CV_16UC1) {
    part.convertTo(target, CV_16U, 257.0);  // full 16-bit range
  } else {
    part.convertTo(target, CV_8U, 1.0 / 257.0);  // a Mono8 view of 16-bit frames, as a camera would give
  }
}

// Scales 8-bit frames to the served format: Mono16 with the given number of
// significant bits (12 gives 0..4095, as a Mono12 camera in a 16-bit container).
cv::Mat to_served(const cv::Mat& frame, bool mono16, int significant_bits) {
  if (!mono16) return frame;
  cv::Mat out;
  if (frame.depth() == CV_16U) return frame;
  frame.convertTo(out, CV_16U, ((1 << significant_bits) - 1) / 255.0);
  return out;
}

std::vector<cv::Mat> simulated_frames(const Settings& s, bool mono16, FILE* truth) {
  rice::sim::SimParams p;
  p.width = static_cast<int>(s.width);
  p.height = static_cast<int>(s.height);
  p.broken_fraction = s.broken_fraction;
  p.coverage = s.coverage;
  p.pixels_per_mm = s.pixels_per_mm;
  rice::sim::ChuteSimulator sim(p, static_cast<uint64_t>(s.seed));
  std::vector<cv::Mat> frames;
  for (long long i = 0; i < s.frames; ++i) {
    rice::sim::SimFrame f = sim.next_frame();
    cv::Mat served = to_served(f.image, mono16, static_cast<int>(s.significant_bits));
    if (truth) {
      unsigned singles = 0, broken = 0;
      for (const auto& k : f.kernels) {
        if (k.status != rice::sim::TruthStatus::single) continue;
        ++singles;
        broken += k.broken;
      }
      // content_hash: the served bytes of a whole frame (rice_tools::frame_content_hash),
      // so a client can tell which frame of the cycle each buffer is.
      const uint64_t hash = rice_tools::frame_content_hash(served.data, served.rows, served.cols * served.elemSize(),
                                                           served.step);
      std::fprintf(truth,
                   "{\"frame\":%lld,\"kernels\":%zu,\"singles\":%u,\"broken_singles\":%u,"
                   "\"content_hash\":\"%016" PRIx64 "\"}\n",
                   i, f.kernels.size(), singles, broken, hash);
    }
    frames.push_back(served);
  }
  return frames;
}

std::vector<cv::Mat> png_frames(const Settings& s, bool mono16) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(s.png_folder)) throw std::runtime_error("--png-folder: no such folder: " + s.png_folder);
  std::vector<cv::Mat> frames;
  for (long long i = 0; s.frames <= 0 || i < s.frames; ++i) {
    char name[512];
    std::snprintf(name, sizeof name, s.png_pattern.c_str(), (int)i);
    const fs::path path = fs::path(s.png_folder) / name;
    if (!fs::exists(path)) break;
    cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (image.empty()) throw std::runtime_error("could not read " + path.string() + " as an image");
    if (image.channels() != 1)
      throw std::runtime_error(path.string() + " is not a greyscale image (this camera is monochrome)");
    if (image.depth() != CV_8U && image.depth() != CV_16U)
      throw std::runtime_error(path.string() + " is neither 8-bit nor 16-bit greyscale");
    if (image.depth() == CV_16U && !mono16)
      throw std::runtime_error(path.string() +
                               " is 16-bit: serve it with --pixel-format mono16 (Mono8 would drop "
                               "its low bits)");
    if (!frames.empty() && image.size() != frames[0].size())
      throw std::runtime_error(path.string() + " is not the size of the first frame");
    frames.push_back(to_served(image, mono16, static_cast<int>(s.significant_bits)));
  }
  if (frames.empty())
    throw std::runtime_error("--png-folder: " + (fs::path(s.png_folder) / s.png_pattern).string() +
                             " matches no file at index 0");
  return frames;
}

gboolean quit_loop(gpointer loop) {
  g_main_loop_quit(static_cast<GMainLoop*>(loop));
  return G_SOURCE_REMOVE;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  rice_cli::Options options(
      "rice-fake-camera [OPTION...]",
      "A GigE Vision camera (Aravis's fake device) that serves simulated chute frames, or the frames\n"
      "of a folder of PNG files, in a loop, on one address. Open it with\n"
      "  aravissrc camera-name=ADDRESS ! video/x-raw,format=GRAY8,width=W,height=H ! ...\n"
      "It runs until SIGINT or SIGTERM, or --timeout.");
  options.text("address", "IPV4", &s.address, "address to listen on (GVCP port 3956)")
      .text("serial", "TEXT", &s.serial, "device serial number")
      .integer("width", "PX", &s.width, "frame width, 1..2048 (the fake sensor's size)")
      .integer("height", "PX", &s.height, "frame height, 1..2048")
      .real("fps", "HZ", &s.fps, "frame rate")
      .text("pixel-format", "mono8|mono16|rgb8", &s.pixel_format,
            "pixel format served by default (rgb8: a colour camera, to test refusals)")
      .integer("significant-bits", "N", &s.significant_bits,
               "mono16 from 8-bit frames: scale 0..255 to 0..2^N-1, N in 9..16 (12: a Mono12 camera)")
      .integer("frames", "N", &s.frames, "frames in the cycle (simulator), or at most this many PNGs (0: all)")
      .integer("seed", "S", &s.seed, "simulator seed")
      .real("broken-fraction", "V", &s.broken_fraction, "simulator: broken share by count, 0..1")
      .real("coverage", "V", &s.coverage, "simulator: share of the frame covered by kernels")
      .real("pixels-per-mm", "V", &s.pixels_per_mm, "simulator: image scale")
      .text("png-folder", "DIR", &s.png_folder, "serve the PNG frames of DIR instead of the simulator")
      .text("png-pattern", "PATTERN", &s.png_pattern, "PNG file names in DIR (printf pattern, from index 0)")
      .text("truth", "FILE", &s.truth_file,
            "simulator: write one JSON line per frame of the cycle (frame, kernels, singles, broken_singles, content_hash)")
      .text("ready-file", "FILE", &s.ready_file, "create FILE once the camera is listening")
      .real("timeout", "S", &s.timeout_s, "exit after this many seconds (0: run until a signal)");
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, nullptr, &stop); rc != 0 || stop) return rc;

  const bool mono16 = s.pixel_format == "mono16", rgb8 = s.pixel_format == "rgb8";
  if (!mono16 && !rgb8 && s.pixel_format != "mono8")
    return options.error("--pixel-format must be mono8, mono16 or rgb8");
  if (s.width < 1 || s.width > ARV_FAKE_CAMERA_SENSOR_WIDTH || s.height < 1 || s.height > ARV_FAKE_CAMERA_SENSOR_HEIGHT)
    return options.error("--width and --height must be in 1..2048 (the fake sensor is 2048 x 2048)");
  if (!(s.fps > 0.0 && s.fps <= 1000.0)) return options.error("--fps must be in (0, 1000]");
  if (s.significant_bits < 9 || s.significant_bits > 16) return options.error("--significant-bits must be in 9..16");
  if (s.frames < 0 || (s.png_folder.empty() && s.frames < 1)) return options.error("--frames must be at least 1");
  if (s.timeout_s < 0.0) return options.error("--timeout must be >= 0");
  if (s.serial.empty() || s.serial.size() >= 16) return options.error("--serial must be 1 to 15 characters");
  GInetAddress* inet = g_inet_address_new_from_string(s.address.c_str());
  if (!inet || g_inet_address_get_family(inet) != G_SOCKET_FAMILY_IPV4) {
    if (inet) g_object_unref(inet);
    return options.error("--address: '" + s.address + "' is not an IPv4 address");
  }
  g_object_unref(inet);

  FrameCycle cycle;
  try {
    if (s.png_folder.empty()) {
      FILE* truth = nullptr;
      if (!s.truth_file.empty() && !(truth = std::fopen(s.truth_file.c_str(), "w"))) {
        std::fprintf(stderr, "rice-fake-camera: could not write %s: %s\n", s.truth_file.c_str(), std::strerror(errno));
        return 1;
      }
      cycle.frames = simulated_frames(s, mono16, truth);
      if (truth && std::fclose(truth) != 0) throw std::runtime_error("could not write " + s.truth_file);
    } else {
      if (!s.truth_file.empty()) return options.error("--truth is for simulated frames, not --png-folder");
      cycle.frames = png_frames(s, mono16);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rice-fake-camera: %s\n", e.what());
    return 1;
  }

  ArvGvFakeCamera* camera = arv_gv_fake_camera_new(s.address.c_str(), s.serial.c_str());
  if (!camera || !arv_gv_fake_camera_is_running(camera)) {
    std::fprintf(stderr,
                 "rice-fake-camera: could not listen on %s port 3956 (is another camera running there, or is the "
                 "address not one of this machine's?)\n",
                 s.address.c_str());
    if (camera) g_object_unref(camera);
    return 1;
  }
  // Ready only once a client can open it by address, as aravissrc will (the
  // device does not say when binding its control port failed).
  bool reachable = false;
  for (int attempt = 0; attempt < 10 && !reachable; ++attempt) {
    GError* error = nullptr;
    ArvCamera* client = arv_camera_new(s.address.c_str(), &error);
    reachable = client != nullptr;
    if (client) g_object_unref(client);
    if (error) g_error_free(error);
    if (!reachable) g_usleep(300 * 1000);
  }
  if (!reachable) {
    std::fprintf(stderr,
                 "rice-fake-camera: the camera on %s does not answer on port 3956 (is another camera or "
                 "arv-fake-gv-camera running there?)\n",
                 s.address.c_str());
    g_object_unref(camera);
    return 1;
  }
  ArvFakeCamera* fake = arv_gv_fake_camera_get_fake_camera(camera);
  // The check took control of the device; give it back at once rather than
  // after the heartbeat timeout, so that the first real client is not refused.
  arv_fake_camera_set_control_channel_privilege(fake, 0);
  const cv::Size size = cycle.frames[0].size();
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_WIDTH, (guint32)size.width);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_HEIGHT, (guint32)size.height);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_PIXEL_FORMAT,
                                 mono16 ? ARV_PIXEL_FORMAT_MONO_16
                                 : rgb8 ? ARV_PIXEL_FORMAT_RGB_8_PACKED
                                        : ARV_PIXEL_FORMAT_MONO_8);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US,
                                 (guint32)(1e6 / s.fps + 0.5));
  arv_fake_camera_set_fill_pattern(fake, fill_frame, &cycle);

  GMainLoop* loop = g_main_loop_new(nullptr, FALSE);
  g_unix_signal_add(SIGINT, quit_loop, loop);
  g_unix_signal_add(SIGTERM, quit_loop, loop);
  if (s.timeout_s > 0.0) g_timeout_add((guint)(s.timeout_s * 1000.0), quit_loop, loop);
  std::printf("rice-fake-camera: serving %zu frames of %dx%d %s at %g fps on %s (serial %s)\n", cycle.frames.size(),
              size.width, size.height,
              mono16 ? "Mono16"
              : rgb8 ? "RGB8"
                     : "Mono8",
              s.fps, s.address.c_str(), s.serial.c_str());
  std::fflush(stdout);
  if (!s.ready_file.empty()) {
    FILE* ready = std::fopen(s.ready_file.c_str(), "w");
    if (ready) std::fclose(ready);
  }
  g_main_loop_run(loop);
  g_main_loop_unref(loop);
  g_object_unref(camera);
  std::fprintf(stderr, "rice-fake-camera: served %" PRIu64 " frames\n", cycle.served.load());
  return 0;
}
