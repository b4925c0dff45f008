// bench_elements: what the GStreamer elements cost on top of the library.
// The same frames go through the library chain (library_chain.h) and through
//   appsrc ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength
//          ! riceclassify ! ricebatch ! fakesink
// alternately, in one process (run it on one core: make bench pins it). Each
// round measures the process's CPU time over N frames, all threads included;
// printed are the medians per frame and the elements' overhead, the ratio of
// the medians minus one (docs/performance.md). A benchmark, not a test.
//
// Usage: bench_elements [--rounds R] [--frames N]   (defaults 7 and 160)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <gst/app/gstappsrc.h>
#include <gst/gst.h>

#include "library_chain.h"
#include "sim/chute_sim.h"
#include "stats/median.h"

namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

constexpr int64_t kFramePeriodNs = 50000000;  // 20 fps

double library_round(const std::vector<cv::Mat>& frames, int n) {
  rice_bench::LibraryChain chain;
  int singles = 0;
  const double start = process_cpu_seconds();
  for (int i = 0; i < n; ++i) singles += chain.process(frames[static_cast<size_t>(i) % frames.size()], i * kFramePeriodNs);
  chain.finish();  // ricebatch closes the partial batch at end-of-stream
  const double seconds = process_cpu_seconds() - start;
  if (singles == 0) std::fprintf(stderr, "bench_elements: the library chain found no single kernel\n");
  return seconds / n;
}

// One round through the elements; returns the CPU seconds per frame, or a negative value after printing why.
double elements_round(const std::vector<cv::Mat>& frames, int n) {
  const cv::Mat& f = frames.front();
  const std::string description =
      "appsrc name=src is-live=false block=true format=time caps=video/x-raw,format=GRAY8,width=" +
      std::to_string(f.cols) + ",height=" + std::to_string(f.rows) +
      ",framerate=20/1 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify "
      "! ricebatch ! fakesink sync=false";
  GError* error = nullptr;
  GstElement* pipeline = gst_parse_launch(description.c_str(), &error);
  if (!pipeline) {
    std::fprintf(stderr, "bench_elements: cannot build the pipeline: %s\n", error ? error->message : "unknown error");
    g_clear_error(&error);
    return -1;
  }
  GstElement* src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
  GstBus* bus = gst_element_get_bus(pipeline);
  double result = -1;
  if (gst_element_set_state(pipeline, GST_STATE_PAUSED) == GST_STATE_CHANGE_FAILURE) {
    std::fprintf(stderr, "bench_elements: the pipeline does not start\n");
  } else {
    gst_element_get_state(pipeline, nullptr, nullptr, 10 * GST_SECOND);
    gst_element_set_state(pipeline, GST_STATE_PLAYING);
    const double start = process_cpu_seconds();
    for (int i = 0; i < n; ++i) {
      const cv::Mat& frame = frames[static_cast<size_t>(i) % frames.size()];
      const size_t size = frame.total();
      // The frame's pixels wrapped, not copied (the elements only read them).
      GstBuffer* buffer = gst_buffer_new_wrapped_full(static_cast<GstMemoryFlags>(0), frame.data, size, 0, size,
                                                      nullptr, nullptr);
      GST_BUFFER_PTS(buffer) = static_cast<GstClockTime>(i) * kFramePeriodNs;
      GST_BUFFER_DURATION(buffer) = kFramePeriodNs;
      if (gst_app_src_push_buffer(GST_APP_SRC(src), buffer) != GST_FLOW_OK) break;
    }
    gst_app_src_end_of_stream(GST_APP_SRC(src));
    GstMessage* message = gst_bus_timed_pop_filtered(bus, 120 * GST_SECOND,
                                                     static_cast<GstMessageType>(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
    const double seconds = process_cpu_seconds() - start;
    if (message && GST_MESSAGE_TYPE(message) == GST_MESSAGE_EOS) {
      result = seconds / n;
    } else if (message) {
      GError* e = nullptr;
      gst_message_parse_error(message, &e, nullptr);
      std::fprintf(stderr, "bench_elements: pipeline error: %s\n", e ? e->message : "unknown");
      g_clear_error(&e);
    } else {
      std::fprintf(stderr, "bench_elements: no end of stream within 120 s\n");
    }
    if (message) gst_message_unref(message);
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(bus);
  gst_object_unref(src);
  gst_object_unref(pipeline);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7, n = 160;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::printf("Usage: bench_elements [--rounds R] [--frames N]\n"
                  "The elements' overhead: the same frames through the library chain and through the\n"
                  "GStreamer elements, alternately, R rounds of N frames (defaults 7 and 160).\n");
      return 0;
    }
    if ((a == "--rounds" || a == "--frames") && i + 1 < argc) {
      const int v = std::atoi(argv[++i]);
      if (v < 1 || v > 100000) {
        std::fprintf(stderr, "bench_elements: %s must be 1..100000, got '%s'\n", a.c_str(), argv[i]);
        return 2;
      }
      (a == "--rounds" ? rounds : n) = v;
    } else {
      std::fprintf(stderr, "bench_elements: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  gst_init(&argc, &argv);
  if (!gst_element_factory_find("ricesegment")) {
    std::fprintf(stderr, "bench_elements: the rice plugin is not on GST_PLUGIN_PATH (. scripts/gst-env.sh build)\n");
    return 1;
  }
  // The frames of bench_chain: 16 simulated 1360x1024 frames, about 60 kernels each.
  rice::sim::SimParams p;
  p.coverage = 0.06;
  rice::sim::ChuteSimulator sim(p, 2024);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 16; ++i) frames.push_back(sim.next_frame().image.clone());
  std::vector<double> library, elements;
  for (int r = 0; r < rounds; ++r) {
    library.push_back(library_round(frames, n));
    const double e = elements_round(frames, n);
    if (e < 0) return 1;
    elements.push_back(e);
    std::printf("round %d: library %.3f ms, elements %.3f ms per frame\n", r + 1, 1e3 * library.back(), 1e3 * e);
  }
  const double lib = rice::median_of(library), el = rice::median_of(elements);
  std::printf("median per frame over %d rounds of %d frames (process CPU time):\n"
              "  library chain  %.3f ms\n  elements       %.3f ms\n"
              "elements' overhead: %+.1f %% (aim: under 10 %%)\n",
              rounds, n, 1e3 * lib, 1e3 * el, 100.0 * (el / lib - 1.0));
  return 0;
}
