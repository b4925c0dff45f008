// rice-soak: the endurance run (make soak). Runs the simulated chute through
// the whole chain, the report writers and the overlay for a number of frames,
// sampling this process's resident memory and open file descriptors, then
// checks every report line. Fails (exit 1) when memory grew by more than the
// allowance after warm-up, when descriptors grew at all, or when a report
// line does not parse or a batch number is skipped. docs/endurance.md.
#include <fcntl.h>
#include <malloc.h>
#include <gst/gst.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <string>
#include <thread>
#include <vector>

#include "report_check.h"

namespace {

const char* kUsage =
    "usage: rice-soak [options]\n"
    "       rice-soak --check-report FILE | --check-grains FILE | --check-csv FILE\n\n"
    "Runs ricesimsrc ! ricecalib ! ricesegment ! ricesingles ! ricelength ! riceclassify !\n"
    "ricebatch (batch, CSV and object reports) ! riceoverlay ! fakesink for a number of\n"
    "frames, sampling resident memory (RSS) and open file descriptors, then parses every\n"
    "report line. Exit status 1 when RSS grew by more than --max-rss-growth-kb after\n"
    "warm-up, descriptors grew at all, a line does not parse, a batch number is skipped,\n"
    "or the object lines do not add up to the batches' object counts. The object report\n"
    "goes through a pipe and is checked as it is written (a million frames need no disk).\n\n"
    "options:\n"
    "  --frames N              frames to run (default 1000000)\n"
    "  --width W, --height H   frame size (default 320 x 240; docs/endurance.md)\n"
    "  --batch-grains N        kernels per batch (default 2000)\n"
    "  --warmup-frames N       frames before the baseline is taken (default half the\n"
    "                          frames, at most 20000: the heap grows to its working size\n"
    "                          over the first 10000 frames, docs/endurance.md)\n"
    "  --sample-every N        frames between samples (default frames / 500, at least 20)\n"
    "  --max-rss-growth-kb K   allowed growth after warm-up (default 2048)\n"
    "  --seed S                ricesimsrc seed (default 1)\n"
    "  --dir DIR               folder for the reports and samples.csv (default: a new\n"
    "                          temporary folder, removed unless --keep)\n"
    "  --keep                  keep the temporary folder\n"
    "  --check-report FILE     only check a batch report (JSON lines); likewise\n"
    "  --check-grains FILE     an object report, and\n"
    "  --check-csv FILE        a batch CSV; exit status 1 on any problem\n"
    "  -h, --help              this text\n";

struct Options {
  uint64_t frames = 1000000;
  int width = 320, height = 240;  // 1360 x 1024 (the camera's) costs 17 times as much per frame
  uint64_t batch_grains = 2000;
  int64_t warmup_frames = -1;
  int64_t sample_every = -1;
  long max_rss_growth_kb = 2048;
  int seed = 1;
  std::string dir;
  bool keep = false;
};

struct Sample {
  uint64_t frame;
  double seconds;
  long rss_kb;
  long heap_kb;  // bytes malloc has handed out and not had back: tells a leak from a heap that fragments
  int fds;
};

long resident_kb() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

// Every arena's chunks in use plus the blocks malloc mapped on their own (frames).
long heap_in_use_kb() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>((m.uordblks + m.hblkhd) / 1024);
}

int open_fds() {
  DIR* d = opendir("/proc/self/fd");
  if (!d) return -1;
  int n = 0;
  while (readdir(d)) n++;
  closedir(d);
  return n - 3;  // ".", ".." and the directory's own descriptor
}

struct Sampler {
  uint64_t every = 1;
  std::atomic<uint64_t> frames{0};
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::vector<Sample> samples;  // written by the streaming thread only, read after it stopped
  FILE* log = nullptr;          // samples.csv, written as the samples are taken (a run cut short keeps them)

  void on_frame() {
    const uint64_t n = ++frames;
    if (n % every != 0) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    samples.push_back({n, s, resident_kb(), heap_in_use_kb(), open_fds()});
    if (log) {
      const Sample& x = samples.back();
      std::fprintf(log, "%" PRIu64 ",%.3f,%ld,%ld,%d\n", x.frame, x.seconds, x.rss_kb, x.heap_kb, x.fds);
      std::fflush(log);
    }
  }
};

GstPadProbeReturn count_frame(GstPad*, GstPadProbeInfo*, gpointer user_data) {
  static_cast<Sampler*>(user_data)->on_frame();
  return GST_PAD_PROBE_OK;
}

// Reads the object report from the pipe as ricebatch writes it.
void read_object_lines(const std::string& fifo, rice_soak::ObjectLineChecker* checker) {
  const int fd = open(fifo.c_str(), O_RDONLY);
  if (fd < 0) return;
  std::string pending;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buf, static_cast<size_t>(n));
    size_t begin = 0;
    for (size_t end; (end = pending.find('\n', begin)) != std::string::npos; begin = end + 1)
      checker->add(pending.substr(begin, end - begin));
    pending.erase(0, begin);
  }
  close(fd);
  checker->finish(pending);
}

int report_problems(const rice_soak::ReportCheck& c, const char* what) {
  for (const std::string& p : c.problems) std::fprintf(stderr, "rice-soak: %s: %s\n", what, p.c_str());
  return c.problems.empty() ? 0 : 1;
}

int check_only(const std::string& kind, const std::string& path) {
  rice_soak::ReportCheck c = kind == "--check-report"   ? rice_soak::check_batch_report(path)
                             : kind == "--check-grains" ? rice_soak::check_object_report(path)
                                                        : rice_soak::check_batch_csv(path);
  std::printf("%s: %" PRIu64 " lines, %" PRIu64 " batches%s, %" PRIu64 " objects, %s\n", path.c_str(), c.lines,
              c.batches, c.last_partial ? " (the last partial)" : "", c.objects,
              c.problems.empty() ? "sound" : "PROBLEMS");
  return report_problems(c, "problem");
}

bool parse_options(int argc, char** argv, Options& o, int& exit_code) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "rice-soak: %s needs a value\n", name);
        exit_code = 2;
        return nullptr;
      }
      return argv[++i];
    };
    auto number = [&](const char* name, auto& out) {
      const char* v = value(name);
      if (!v) return false;
      char* end = nullptr;
      const long long n = std::strtoll(v, &end, 10);
      if (!*v || *end || n < 0) {
        std::fprintf(stderr, "rice-soak: %s takes a whole number >= 0, not '%s'\n", name, v);
        exit_code = 2;
        return false;
      }
      out = static_cast<std::remove_reference_t<decltype(out)>>(n);
      return true;
    };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      exit_code = 0;
      return false;
    }
    if (a == "--check-report" || a == "--check-grains" || a == "--check-csv") {
      const char* v = value(a.c_str());
      exit_code = v ? check_only(a, v) : 2;
      return false;
    }
    bool ok = true;
    if (a == "--frames") ok = number("--frames", o.frames);
    else if (a == "--width") ok = number("--width", o.width);
    else if (a == "--height") ok = number("--height", o.height);
    else if (a == "--batch-grains") ok = number("--batch-grains", o.batch_grains);
    else if (a == "--warmup-frames") ok = number("--warmup-frames", o.warmup_frames);
    else if (a == "--sample-every") ok = number("--sample-every", o.sample_every);
    else if (a == "--max-rss-growth-kb") ok = number("--max-rss-growth-kb", o.max_rss_growth_kb);
    else if (a == "--seed") ok = number("--seed", o.seed);
    else if (a == "--dir") {
      const char* v = value("--dir");
      ok = v != nullptr;
      if (v) o.dir = v;
    }
    else if (a == "--keep") o.keep = true;
    else {
      std::fprintf(stderr, "rice-soak: unknown option '%s' (--help)\n", a.c_str());
      exit_code = 2;
      return false;
    }
    if (!ok) {
      if (exit_code == 0) exit_code = 2;
      return false;
    }
  }
  if (o.frames == 0 || o.width < 64 || o.height < 64) {
    std::fprintf(stderr, "rice-soak: --frames must be > 0 and the frame at least 64 x 64\n");
    exit_code = 2;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  int exit_code = 0;
  if (!parse_options(argc, argv, o, exit_code)) return exit_code;
  gst_init(nullptr, nullptr);
  const uint64_t warmup =
      o.warmup_frames >= 0 ? static_cast<uint64_t>(o.warmup_frames) : std::min<uint64_t>(o.frames / 2, 20000);
  Sampler sampler;
  sampler.every = o.sample_every > 0 ? static_cast<uint64_t>(o.sample_every) : std::max<uint64_t>(o.frames / 500, 20);

  bool temporary = o.dir.empty();
  if (temporary) {
    char tmpl[] = "/tmp/rice-soak-XXXXXX";
    if (!mkdtemp(tmpl)) {
      std::perror("rice-soak: mkdtemp");
      return 2;
    }
    o.dir = tmpl;
  } else if (g_mkdir_with_parents(o.dir.c_str(), 0755) != 0) {
    std::fprintf(stderr, "rice-soak: cannot create %s\n", o.dir.c_str());
    return 2;
  }
  const std::string report = o.dir + "/batches.jsonl", csv = o.dir + "/batches.csv",
                    fifo = o.dir + "/objects.fifo";
  unlink(fifo.c_str());
  if (mkfifo(fifo.c_str(), 0600) != 0) {
    std::perror("rice-soak: mkfifo");
    return 2;
  }
  const std::string samples_path = o.dir + "/samples.csv";
  sampler.log = std::fopen(samples_path.c_str(), "w");
  if (!sampler.log) {
    std::fprintf(stderr, "rice-soak: cannot write %s\n", samples_path.c_str());
    return 2;
  }
  std::fprintf(sampler.log, "frame,seconds,rss_kb,heap_kb,fds\n");
  rice_soak::ObjectLineChecker objects;
  std::thread reader(read_object_lines, fifo, &objects);

  char* launch = g_strdup_printf(
      "ricesimsrc num-buffers=%" PRIu64 " seed=%d width=%d height=%d ! ricecalib pixels-per-mm=12 ! ricesegment ! "
      "ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=%" PRIu64
      " report-location=%s csv-location=%s grains-location=%s ! riceoverlay ! fakesink name=sink sync=false",
      o.frames, o.seed, o.width, o.height, o.batch_grains, report.c_str(), csv.c_str(), fifo.c_str());
  std::printf("rice-soak: gst-launch-1.0 %s\n", launch);
  GError* error = nullptr;
  GstElement* pipeline = gst_parse_launch(launch, &error);
  g_free(launch);
  if (!pipeline) {
    std::fprintf(stderr, "rice-soak: %s\n", error ? error->message : "cannot build the pipeline");
    return 2;
  }
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstPad* pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, count_frame, &sampler, nullptr);
  gst_object_unref(pad);
  gst_object_unref(sink);

  sampler.start = std::chrono::steady_clock::now();
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  GstBus* bus = gst_element_get_bus(pipeline);
  GstMessage* msg =
      gst_bus_timed_pop_filtered(bus, GST_CLOCK_TIME_NONE, (GstMessageType)(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  std::string pipeline_error;
  if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
    GError* e = nullptr;
    gchar* debug = nullptr;
    gst_message_parse_error(msg, &e, &debug);
    pipeline_error = std::string(e->message) + " (" + (debug ? debug : "") + ")";
    g_error_free(e);
    g_free(debug);
  }
  gst_message_unref(msg);
  gst_object_unref(bus);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sampler.start).count();
  gst_element_set_state(pipeline, GST_STATE_NULL);  // ricebatch closes its files: the reader sees the end
  gst_object_unref(pipeline);
  {  // If the pipeline failed before ricebatch opened the pipe, open it ourselves so the reader ends.
    const int fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) close(fd);
  }
  reader.join();
  std::fclose(sampler.log);

  int failures = 0;
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "rice-soak: FAIL: %s\n", what.c_str());
    failures++;
  };
  if (!pipeline_error.empty()) fail("the pipeline stopped with an error: " + pipeline_error);
  const uint64_t frames = sampler.frames.load();
  if (frames != o.frames) fail(std::to_string(frames) + " frames reached the sink of " + std::to_string(o.frames));

  // Memory and descriptors after warm-up.
  const std::vector<Sample>& s = sampler.samples;
  const auto first_after = std::find_if(s.begin(), s.end(), [&](const Sample& x) { return x.frame >= warmup; });
  long base_rss = -1, max_rss = -1, base_heap = -1, max_heap = -1;
  int base_fds = -1, max_fds = -1;
  double slope_kb_per_100k = 0.0;
  if (first_after == s.end() || first_after + 1 == s.end()) {
    fail("too few samples after warm-up (" + std::to_string(warmup) + " frames) to judge growth");
  } else {
    base_rss = first_after->rss_kb;
    base_heap = first_after->heap_kb;
    base_fds = first_after->fds;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (auto it = first_after; it != s.end(); ++it) {
      max_rss = std::max(max_rss, it->rss_kb);
      max_heap = std::max(max_heap, it->heap_kb);
      max_fds = std::max(max_fds, it->fds);
      const double x = static_cast<double>(it->frame), y = static_cast<double>(it->rss_kb);
      sx += x, sy += y, sxx += x * x, sxy += x * y, n += 1;
    }
    const double var = sxx - sx * sx / n;
    if (var > 0) slope_kb_per_100k = (sxy - sx * sy / n) / var * 1e5;
    if (max_rss - base_rss > o.max_rss_growth_kb)
      fail("resident memory grew by " + std::to_string(max_rss - base_rss) + " kB after warm-up (allowed " +
           std::to_string(o.max_rss_growth_kb) + " kB)");
    if (max_fds > base_fds)
      fail("open descriptors grew from " + std::to_string(base_fds) + " to " + std::to_string(max_fds));
  }

  // Every report line, and the files against each other.
  const rice_soak::ReportCheck batches = rice_soak::check_batch_report(report);
  const rice_soak::ReportCheck rows = rice_soak::check_batch_csv(csv);
  const rice_soak::ReportCheck& lines = objects.result();
  if (report_problems(batches, "batch report") + report_problems(rows, "batch CSV") +
          report_problems(lines, "object report") >
      0)
    fail("report lines that do not parse or do not follow on");
  if (batches.batches == 0) fail("no batch line");
  if (rows.batches != batches.batches)
    fail("the CSV has " + std::to_string(rows.batches) + " batches, the JSON report " +
         std::to_string(batches.batches));
  if (batches.frames != frames)
    fail("the batches count " + std::to_string(batches.frames) + " frames of " + std::to_string(frames));
  if (lines.objects != batches.objects)
    fail("the object report has " + std::to_string(lines.objects) + " lines, the batches count " +
         std::to_string(batches.objects) + " objects");

  std::printf(
      "rice-soak: %" PRIu64 " frames of %dx%d in %.0f s (%.1f fps); %" PRIu64 " batches (last partial: %s), %" PRIu64
      " object lines\n"
      "rice-soak: RSS after warm-up (%" PRIu64 " frames) %ld kB, highest after %ld kB: growth %ld kB (allowed %ld); "
      "trend %+.1f kB per 100,000 frames; final %ld kB\n"
      "rice-soak: malloc'd and not freed after warm-up %ld kB, highest after %ld kB\n"
      "rice-soak: open descriptors after warm-up %d, highest after %d\n",
      frames, o.width, o.height, seconds, seconds > 0 ? frames / seconds : 0.0, batches.batches,
      batches.last_partial ? "yes" : "no", lines.objects, warmup, base_rss, max_rss, max_rss - base_rss,
      o.max_rss_growth_kb, slope_kb_per_100k, s.empty() ? -1L : s.back().rss_kb, base_heap, max_heap, base_fds,
      max_fds);
  unlink(fifo.c_str());
  if (temporary && !o.keep && failures == 0) {
    for (const std::string& p : {report, csv, samples_path}) unlink(p.c_str());
    rmdir(o.dir.c_str());
  } else {
    std::printf("rice-soak: reports and samples.csv in %s\n", o.dir.c_str());
  }
  std::printf("rice-soak: %s\n", failures == 0 ? "PASS" : "FAIL");
  return failures == 0 ? 0 : 1;
}
