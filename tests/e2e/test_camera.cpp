// End to end from a GigE Vision camera: rice-fake-camera (Aravis's fake
// device on 127.0.0.1, serving simulated chute frames) read by aravissrc,
// measured by the whole chain, and checked against the simulator's truth.
// Cameras are opened by address only (no discovery broadcast), on loopback
// only; every camera process is killed however the test ends (destructor,
// parent-death signal, and the camera's own --timeout).
#include <gtest/gtest.h>

#include <glib/gstdio.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "common/frame_hash.h"
#include "gst_test_support.h"

using namespace rice_test;

namespace {

const char* kAddress = "127.0.0.1";

std::string temp_dir() {
  gchar* d = g_dir_make_tmp("rice-camera-XXXXXX", nullptr);
  std::string s = d;
  g_free(d);
  return s;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

// The integer after "key": in a flat JSON line.
long long json_int(const std::string& line, const std::string& key) {
  const size_t at = line.find("\"" + key + "\":");
  if (at == std::string::npos) return -1;
  return std::atoll(line.c_str() + at + key.size() + 3);
}

void die_with_parent(gpointer) { prctl(PR_SET_PDEATHSIG, SIGKILL); }

// A rice-fake-camera process, killed when this goes out of scope.
class CameraProcess {
 public:
  explicit CameraProcess(std::vector<std::string> args) : dir_(temp_dir()) {
    truth_ = dir_ + "/truth.jsonl";
    const std::string ready = dir_ + "/ready";
    std::vector<std::string> argv = {std::getenv("RICE_FAKE_CAMERA"),
                                     "--address",
                                     kAddress,
                                     "--ready-file",
                                     ready,
                                     "--timeout",
                                     "150"};
    // The simulator's truth, unless the camera serves PNG files (which have none).
    if (std::find(args.begin(), args.end(), "--png-folder") == args.end()) {
      argv.push_back("--truth");
      argv.push_back(truth_);
    }
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<gchar*> c_argv;
    for (auto& a : argv) c_argv.push_back(const_cast<gchar*>(a.c_str()));
    c_argv.push_back(nullptr);
    GError* err = nullptr;
    if (!g_spawn_async(nullptr, c_argv.data(), nullptr, G_SPAWN_DO_NOT_REAP_CHILD, die_with_parent, nullptr, &pid_,
                       &err)) {
      ADD_FAILURE() << "could not start rice-fake-camera: " << (err ? err->message : "?");
      if (err) g_error_free(err);
      pid_ = 0;
      return;
    }
    // Rendering the cycle takes a few seconds; the camera says when it listens.
    for (int i = 0; i < 1200 && !g_file_test(ready.c_str(), G_FILE_TEST_EXISTS); ++i) {
      if (exited()) break;
      g_usleep(50 * 1000);
    }
    ready_ = g_file_test(ready.c_str(), G_FILE_TEST_EXISTS);
  }
  ~CameraProcess() { kill_now(SIGTERM); }
  bool ready() const { return ready_; }
  const std::string& truth_file() const { return truth_; }
  void kill_now(int sig) {
    if (pid_ <= 0) return;
    kill(pid_, sig);
    for (int i = 0; i < 100; ++i) {  // 5 s, then SIGKILL
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = 0;
        return;
      }
      g_usleep(50 * 1000);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = 0;
  }

 private:
  bool exited() {
    if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = 0;
      return true;
    }
    return false;
  }
  std::string dir_, truth_;
  GPid pid_ = 0;
  bool ready_ = false;
};

// The string after "key": in a flat JSON line.
std::string json_string(const std::string& line, const std::string& key) {
  const size_t at = line.find("\"" + key + "\":\"");
  if (at == std::string::npos) return "";
  const size_t begin = at + key.size() + 4;
  const size_t end = line.find('"', begin);
  return end == std::string::npos ? "" : line.substr(begin, end - begin);
}

struct Truth {
  unsigned long long frames = 0, singles = 0, broken = 0;
  // Per frame of the cycle, in order.
  std::vector<uint64_t> content_hashes;
  std::vector<long long> frame_singles, frame_broken;
};

Truth cycle_truth(const std::string& path) {
  Truth t;
  for (const std::string& l : read_lines(path)) {
    t.frames++;
    t.frame_singles.push_back(json_int(l, "singles"));
    t.frame_broken.push_back(json_int(l, "broken_singles"));
    t.singles += t.frame_singles.back();
    t.broken += t.frame_broken.back();
    t.content_hashes.push_back(std::strtoull(json_string(l, "content_hash").c_str(), nullptr, 16));
  }
  return t;
}

// The position in the camera's cycle of each frame received (-1: not a frame
// of the cycle), from the content hashes the camera wrote.
std::vector<long> cycle_positions(const Truth& t, const std::vector<uint64_t>& received) {
  std::vector<long> positions;
  for (uint64_t h : received) {
    const auto it = std::find(t.content_hashes.begin(), t.content_hashes.end(), h);
    positions.push_back(it == t.content_hashes.end() ? -1 : (long)(it - t.content_hashes.begin()));
  }
  return positions;
}

// What a pipeline run saw.
struct LiveRun {
  std::string error, error_source;
  std::vector<GstStructure*> batches;
  std::vector<GstClockTime> source_pts, sink_pts;
  std::vector<uint64_t> source_hashes;  // frame_content_hash of each buffer the camera element pushed
  gboolean live = FALSE;
  GstClockTime min_latency = GST_CLOCK_TIME_NONE;
  bool latency_answered = false;
  ~LiveRun() {
    for (auto* s : batches) gst_structure_free(s);
  }
};

GstPadProbeReturn record_pts(GstPad*, GstPadProbeInfo* info, gpointer data) {
  auto* v = static_cast<std::vector<GstClockTime>*>(data);
  v->push_back(GST_BUFFER_PTS(GST_PAD_PROBE_INFO_BUFFER(info)));
  return GST_PAD_PROBE_OK;
}

// The whole buffer's bytes: aravissrc's rows are packed (1360 px wide), as the camera served them.
GstPadProbeReturn record_content_hash(GstPad*, GstPadProbeInfo* info, gpointer data) {
  auto* v = static_cast<std::vector<uint64_t>*>(data);
  GstMapInfo map;
  if (!gst_buffer_map(GST_PAD_PROBE_INFO_BUFFER(info), &map, GST_MAP_READ)) {
    v->push_back(0);
    return GST_PAD_PROBE_OK;
  }
  v->push_back(rice_tools::frame_content_hash(map.data, 1, map.size, map.size));
  gst_buffer_unmap(GST_PAD_PROBE_INFO_BUFFER(info), &map);
  return GST_PAD_PROBE_OK;
}

// Runs description (with elements named "camera-127.0.0.1" and "sink") until EOS or
// an error; on_batch is called after each rice-batch message (may stop early
// by returning false: then the camera is left to the caller).
LiveRun run_live(const std::string& description, const std::function<void(size_t)>& on_batch = nullptr,
                 GstClockTime timeout = 90 * GST_SECOND) {
  LiveRun r;
  GError* err = nullptr;
  GstElement* pipeline = gst_parse_launch(description.c_str(), &err);
  if (!pipeline || err) {
    r.error = std::string("parse: ") + (err ? err->message : "?");
    if (err) g_error_free(err);
    return r;
  }
  GstElement* camera = gst_bin_get_by_name(GST_BIN(pipeline), (std::string("camera-") + kAddress).c_str());
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstPad* src_pad = gst_element_get_static_pad(camera, "src");
  GstPad* sink_pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(src_pad, GST_PAD_PROBE_TYPE_BUFFER, record_pts, &r.source_pts, nullptr);
  gst_pad_add_probe(src_pad, GST_PAD_PROBE_TYPE_BUFFER, record_content_hash, &r.source_hashes, nullptr);
  gst_pad_add_probe(sink_pad, GST_PAD_PROBE_TYPE_BUFFER, record_pts, &r.sink_pts, nullptr);
  GstBus* bus = gst_element_get_bus(pipeline);
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  const GstClockTime deadline = gst_util_get_timestamp() + timeout;
  for (;;) {
    const GstClockTime now = gst_util_get_timestamp();
    if (now >= deadline) {
      r.error = "timeout";
      break;
    }
    GstMessage* msg = gst_bus_timed_pop_filtered(
        bus, 100 * GST_MSECOND, (GstMessageType)(GST_MESSAGE_EOS | GST_MESSAGE_ERROR | GST_MESSAGE_ELEMENT));
    if (!r.latency_answered && r.sink_pts.size() > 5) {
      GstQuery* q = gst_query_new_latency();
      if (gst_element_query(pipeline, q)) {
        r.latency_answered = true;
        gst_query_parse_latency(q, &r.live, &r.min_latency, nullptr);
      }
      gst_query_unref(q);
    }
    if (!msg) continue;
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
      GError* e = nullptr;
      gchar* dbg = nullptr;
      gst_message_parse_error(msg, &e, &dbg);
      gchar* path = gst_object_get_path_string(GST_MESSAGE_SRC(msg));
      r.error = std::string(e ? e->message : "error") + (dbg ? std::string(" | ") + dbg : "");
      r.error_source = path ? path : "";
      g_free(path);
      if (e) g_error_free(e);
      g_free(dbg);
      gst_message_unref(msg);
      break;
    }
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS) {
      gst_message_unref(msg);
      break;
    }
    const GstStructure* s = gst_message_get_structure(msg);
    if (s && gst_structure_has_name(s, "rice-batch")) {
      r.batches.push_back(gst_structure_copy(s));
      if (on_batch) on_batch(r.batches.size());
    }
    gst_message_unref(msg);
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(src_pad);
  gst_object_unref(sink_pad);
  gst_object_unref(camera);
  gst_object_unref(sink);
  gst_object_unref(bus);
  gst_object_unref(pipeline);
  return r;
}

std::string camera_source(const std::string& format = "GRAY8") {
  // Named after the camera, as pipelines/measure-camera.sh names it, so that
  // aravissrc's errors (which do not say the address) name the camera.
  return std::string("aravissrc name=camera-") + kAddress + " camera-name=" + kAddress +
         " ! video/x-raw,format=" + format + ",width=1360,height=1024,framerate=20/1";
}

const char* kChain = "ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify";

// Runs `frames` live frames from a camera (serving a cycle of 100 simulated
// frames) started with camera_args, read as caps_format, through the whole
// chain; checks the batch against the truth of the frames received, each
// identified by its content.
void check_batch_against_truth(const std::vector<std::string>& camera_args, const std::string& caps_format,
                               unsigned frames, double min_truth_singles) {
  std::vector<std::string> args = {"--frames", "100", "--coverage", "0.03", "--seed", "11"};
  args.insert(args.end(), camera_args.begin(), camera_args.end());
  CameraProcess camera(args);
  ASSERT_TRUE(camera.ready()) << "rice-fake-camera did not start";
  const Truth cycle = cycle_truth(camera.truth_file());
  ASSERT_EQ(cycle.frames, 100u);
  const std::string report = temp_dir() + "/batches.jsonl";
  const LiveRun r = run_live(std::string("aravissrc name=camera-") + kAddress + " camera-name=" + kAddress +
                             " num-buffers=" + std::to_string(frames) + " ! video/x-raw,format=" + caps_format +
                             ",width=1360,height=1024,framerate=20/1 ! " + kChain +
                             " ! ricebatch batch-grains=0 report-location=" + report +
                             " ! fakesink name=sink sync=true");
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.sink_pts.size(), frames);
  // Frames lost between camera and aravissrc, by the camera's own count:
  // each buffer is a frame of the cycle, and a gap in the cycle positions is
  // a frame the camera served that never arrived. (Not by the timestamps'
  // span: the fake device's clock jitters with the machine's load by more
  // than a frame over 300 frames.) On loopback a frame is lost only when the
  // receiving thread misses a whole frame's packets (the fake device does not
  // resend), which a 2-core machine under 5x its load does about once in a
  // few hundred frames, and under 15x (six parallel builds) 4 Mono16 frames in
  // 204; a chain too slow for the frame rate loses one in every few
  // (aravissrc runs out of buffers), which the 5 % bound still catches.
  ASSERT_EQ(r.source_pts.size(), frames);
  ASSERT_EQ(r.source_hashes.size(), frames);
  const std::vector<long> positions = cycle_positions(cycle, r.source_hashes);
  const long n = (long)cycle.frames;
  long dropped = 0;
  for (size_t i = 0; i < positions.size(); ++i) {
    ASSERT_NE(positions[i], -1) << "buffer " << i << " is no frame of the camera's cycle";
    if (i > 0) dropped += ((positions[i] - positions[i - 1] - 1) % n + n) % n;
  }
  ::testing::Test::RecordProperty("frames_dropped", (int)dropped);
  EXPECT_LE(dropped, (long)frames / 20) << dropped << " of " << frames + dropped << " camera frames were dropped";
  // The truth of exactly the frames received.
  double truth_singles = 0.0, truth_broken = 0.0;
  for (long p : positions) {
    truth_singles += cycle.frame_singles[p];
    truth_broken += cycle.frame_broken[p];
  }
  // Timestamps pass through the chain unchanged.
  EXPECT_EQ(r.sink_pts, r.source_pts);
  // The elements answer the latency query of a live pipeline.
  EXPECT_TRUE(r.latency_answered);
  EXPECT_TRUE(r.live);

  ASSERT_EQ(r.batches.size(), 1u);
  guint64 singles = 0, broken = 0, batch_frames = 0;
  double pct = NAN;
  gst_structure_get_uint64(r.batches[0], "singles", &singles);
  gst_structure_get_uint64(r.batches[0], "broken_count", &broken);
  gst_structure_get_uint64(r.batches[0], "frames", &batch_frames);
  gst_structure_get_double(r.batches[0], "broken_pct_count", &pct);
  EXPECT_EQ(batch_frames, frames);
  const double truth_pct = 100.0 * truth_broken / truth_singles;
  ASSERT_GT(truth_singles, min_truth_singles);
  // The foundation's acceptance: within 0.5 points of the truth, about as many singles.
  EXPECT_NEAR(pct, truth_pct, 0.5) << "measured " << broken << "/" << singles << ", truth " << truth_broken << "/"
                                   << truth_singles;
  EXPECT_NEAR((double)singles, truth_singles, 0.03 * truth_singles);
  // And the report file holds the same batch.
  const auto lines = read_lines(report);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(json_int(lines[0], "singles"), (long long)singles);
}

}  // namespace

// The integration test: 300 live frames from the camera through the
// whole chain; the batch against the truth of the frames served.
TEST(Camera, BatchReportFromTheCameraMatchesTheSimulatorTruth) {
  check_batch_against_truth({}, "GRAY8", 300, 2000.0);
}

// A Mono12 camera: Mono16 pixels holding 12 significant bits (0..4095), read
// as GRAY16_LE; the chain bins them over their occupied range
// (lib/segment/grey_binning.h). Shorter: 200 frames.
TEST(Camera, Mono12InSixteenBitsMatchesTheSimulatorTruthAsMono8Does) {
  check_batch_against_truth({"--pixel-format", "mono16", "--significant-bits", "12"}, "GRAY16_LE", 200, 1300.0);
}

// Unplugging the camera mid-run: an error that names the camera, and every
// batch completed before it already in the report file.
TEST(Camera, UnpluggedCameraIsAnErrorNamingItAndCompleteBatchesAreOnDisk) {
  auto camera = std::make_unique<CameraProcess>(std::vector<std::string>{"--frames", "20", "--seed", "3"});
  ASSERT_TRUE(camera->ready());
  const std::string report = temp_dir() + "/batches.jsonl";
  const LiveRun r = run_live(
      camera_source() + " ! " + kChain + " ! ricebatch batch-grains=300 report-location=" + report +
          " ! fakesink name=sink sync=false",
      [&](size_t n) {
        if (n == 3) camera->kill_now(SIGKILL);  // the cable is pulled after the third batch
      },
      60 * GST_SECOND);
  EXPECT_NE(r.error, "timeout");
  ASSERT_NE(r.error, "") << "no error after the camera went away";
  EXPECT_NE((r.error + r.error_source).find(kAddress), std::string::npos)
      << "the error does not name the camera: " << r.error << " from " << r.error_source;
  ASSERT_GE(r.batches.size(), 3u);
  // Every complete batch posted is on disk, in order. The source ends the
  // stream after its error, so ricebatch may also have written the batch in
  // progress as a partial one (docs/reports.md) before the pipeline stopped:
  // whether it did depends on how many frames were still queued.
  const auto lines = read_lines(report);
  ASSERT_GE(lines.size(), r.batches.size());
  ASSERT_LE(lines.size(), r.batches.size() + 1);
  for (size_t i = 0; i < r.batches.size(); ++i) {
    EXPECT_NE(lines[i].find("\"partial\":false"), std::string::npos) << lines[i];
    EXPECT_EQ(json_int(lines[i], "batch"), static_cast<long long>(i)) << lines[i];
  }
  if (lines.size() > r.batches.size()) EXPECT_NE(lines.back().find("\"partial\":true"), std::string::npos) << lines.back();
}

// pipelines/measure-camera.sh, as docs/field.md tells users to run it, against the camera.
TEST(Camera, MeasureCameraScriptWritesTheReport) {
  CameraProcess camera({"--frames", "20"});
  ASSERT_TRUE(camera.ready());
  const std::string report = temp_dir() + "/batches.jsonl";
  const std::string script = std::string(std::getenv("RICE_SOURCE_ROOT")) + "/pipelines/measure-camera.sh";
  gchar* argv[] = {const_cast<gchar*>(script.c_str()),
                   const_cast<gchar*>("-n"),
                   const_cast<gchar*>("60"),
                   const_cast<gchar*>("-g"),
                   const_cast<gchar*>("0"),
                   const_cast<gchar*>("-e"),
                   const_cast<gchar*>("5000"),
                   const_cast<gchar*>("-o"),
                   const_cast<gchar*>(report.c_str()),
                   const_cast<gchar*>(kAddress),
                   nullptr};
  gchar* err = nullptr;
  gint status = -1;
  ASSERT_TRUE(g_spawn_sync(nullptr, argv, nullptr, G_SPAWN_DEFAULT, nullptr, nullptr, nullptr, &err, &status, nullptr));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << err;
  g_free(err);
  const auto lines = read_lines(report);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(json_int(lines[0], "frames"), 60);
  EXPECT_GT(json_int(lines[0], "singles"), 500);
}

// pipelines/calibrate.sh from a camera: the fake camera serves a simulated
// target seen through the 8 mm lens preset; the script fits and writes the file.
TEST(Camera, CalibrateScriptFitsTheTargetTheCameraSees) {
  const std::string folder = temp_dir() + "/target";
  const std::string render = std::string(std::getenv("RICE_SIM")) + " --target --lens 8mm --seed 4 --target-name frame_00000.png --output " +
                             folder + " > /dev/null";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  CameraProcess camera({"--png-folder", folder});
  ASSERT_TRUE(camera.ready());
  const std::string calibration = temp_dir() + "/chute.yaml";
  const std::string script = std::string(std::getenv("RICE_SOURCE_ROOT")) + "/pipelines/calibrate.sh";
  gchar* argv[] = {const_cast<gchar*>(script.c_str()), const_cast<gchar*>("-o"),
                   const_cast<gchar*>(calibration.c_str()), const_cast<gchar*>("-c"),
                   const_cast<gchar*>(kAddress), nullptr};
  gchar* out = nullptr;
  gchar* err = nullptr;
  gint status = -1;
  ASSERT_TRUE(g_spawn_sync(nullptr, argv, nullptr, G_SPAWN_DEFAULT, nullptr, nullptr, &out, &err, &status, nullptr));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << err;
  EXPECT_NE(std::string(out ? out : "").find("eps-sigma-um-after "), std::string::npos) << out;
  g_free(out);
  g_free(err);
  EXPECT_TRUE(g_file_test(calibration.c_str(), G_FILE_TEST_EXISTS));
  g_remove(calibration.c_str());
  g_remove((folder + "/frame_00000.png").c_str());
  g_remove((folder + "/truth.jsonl").c_str());
  g_rmdir(folder.c_str());
}
