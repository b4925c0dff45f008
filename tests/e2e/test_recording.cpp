// Recording: pipelines/record-annotated.sh writes an annotated video a
// standard player opens (decoded back here with uridecodebin) and, on request,
// the raw frames losslessly; pipelines/measure-recording.sh re-measures those
// to the same batches. Report files on a full disk are an error, not a crash.
#include <gtest/gtest.h>

#include <glib/gstdio.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "gst_test_support.h"

using namespace rice_test;

namespace {

std::string temp_dir() {
  gchar* d = g_dir_make_tmp("rice-recording-XXXXXX", nullptr);
  std::string s = d;
  g_free(d);
  return s;
}

std::string source_root() { return std::getenv("RICE_SOURCE_ROOT"); }

// Runs a pipeline script; returns its exit status, stderr in *err.
int run_script(const std::vector<std::string>& args, std::string* err = nullptr) {
  std::vector<gchar*> argv;
  for (const auto& a : args) argv.push_back(const_cast<gchar*>(a.c_str()));
  argv.push_back(nullptr);
  gchar* standard_error = nullptr;
  gint status = -1;
  GError* e = nullptr;
  if (!g_spawn_sync(nullptr, argv.data(), nullptr, G_SPAWN_DEFAULT, nullptr, nullptr, nullptr, &standard_error, &status,
                    &e)) {
    ADD_FAILURE() << "could not run " << args[0] << ": " << (e ? e->message : "?");
    if (e) g_error_free(e);
    return -1;
  }
  if (err) *err = standard_error ? standard_error : "";
  g_free(standard_error);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

std::string json_field(const std::string& line, const std::string& key) {
  const size_t at = line.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  const size_t start = at + key.size() + 3;
  return line.substr(start, line.find_first_of(",}", start) - start);
}

struct Decoded {
  std::string error;
  int frames = 0;
  int width = 0, height = 0;
  GstClockTime duration = GST_CLOCK_TIME_NONE;
  GstClockTime last_end = 0;
};

GstPadProbeReturn count_frame(GstPad*, GstPadProbeInfo* info, gpointer data) {
  auto* d = static_cast<Decoded*>(data);
  GstBuffer* b = GST_PAD_PROBE_INFO_BUFFER(info);
  d->frames++;
  if (GST_BUFFER_PTS_IS_VALID(b) && GST_BUFFER_DURATION_IS_VALID(b))
    d->last_end = std::max(d->last_end, GST_BUFFER_PTS(b) + GST_BUFFER_DURATION(b));
  return GST_PAD_PROBE_OK;
}

// Decodes a file as a player would (uridecodebin) and counts its frames.
Decoded decode(const std::string& path) {
  Decoded d;
  gchar* uri = gst_filename_to_uri(path.c_str(), nullptr);
  const std::string desc = std::string("uridecodebin uri=") + uri + " ! videoconvert ! fakesink name=sink sync=false";
  g_free(uri);
  GstElement* pipeline = gst_parse_launch(desc.c_str(), nullptr);
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstPad* pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, count_frame, &d, nullptr);
  gst_element_set_state(pipeline, GST_STATE_PAUSED);
  if (gst_element_get_state(pipeline, nullptr, nullptr, 30 * GST_SECOND) != GST_STATE_CHANGE_SUCCESS) {
    d.error = "does not preroll";
  } else {
    gint64 duration = -1;
    if (gst_element_query_duration(pipeline, GST_FORMAT_TIME, &duration)) d.duration = duration;
    if (GstCaps* caps = gst_pad_get_current_caps(pad)) {
      const GstStructure* s = gst_caps_get_structure(caps, 0);
      gst_structure_get_int(s, "width", &d.width);
      gst_structure_get_int(s, "height", &d.height);
      gst_caps_unref(caps);
    }
    gst_element_set_state(pipeline, GST_STATE_PLAYING);
    GstBus* bus = gst_element_get_bus(pipeline);
    GstMessage* m =
        gst_bus_timed_pop_filtered(bus, 60 * GST_SECOND, (GstMessageType)(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
    if (!m)
      d.error = "timeout";
    else if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR)
      d.error = "decoding error";
    if (m) gst_message_unref(m);
    gst_object_unref(bus);
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pad);
  gst_object_unref(sink);
  gst_object_unref(pipeline);
  return d;
}

void expect_clip(const std::string& path, int frames, int width, int height, double fps) {
  const Decoded d = decode(path);
  ASSERT_EQ(d.error, "") << path;
  EXPECT_EQ(d.frames, frames);
  EXPECT_EQ(d.width, width);
  EXPECT_EQ(d.height, height);
  const double expected_s = frames / fps;
  ASSERT_TRUE(GST_CLOCK_TIME_IS_VALID(d.duration)) << "no duration in " << path;
  EXPECT_NEAR((double)d.duration / GST_SECOND, expected_s, 0.5 / fps);
  EXPECT_NEAR((double)d.last_end / GST_SECOND, expected_s, 0.5 / fps);
}

}  // namespace

TEST(Recording, AnnotatedWebmDecodesBackWithItsFramesSizeAndDuration) {
  const std::string dir = temp_dir();
  const std::string video = dir + "/annotated.webm", report = dir + "/batches.jsonl";
  std::string err;
  ASSERT_EQ(
      run_script({source_root() + "/pipelines/record-annotated.sh", "-S", "-n", "40", "-g", "300", "-o", report, video},
                 &err),
      0)
      << err;
  expect_clip(video, 40, 1360, 1024, 20.0);
  // The report is written as usual beside the video.
  EXPECT_GE(read_lines(report).size(), 1u);
}

TEST(Recording, RawRecordingRemeasuresToTheSameBatches) {
  const std::string dir = temp_dir();
  const std::string video = dir + "/annotated.webm", raw = dir + "/raw.mkv";
  const std::string live = dir + "/live.jsonl", again = dir + "/again.jsonl";
  std::string err;
  ASSERT_EQ(run_script({source_root() + "/pipelines/record-annotated.sh", "-S", "-n", "60", "-g", "400", "-o", live,
                        "-r", raw, video},
                       &err),
            0)
      << err;
  expect_clip(raw, 60, 1360, 1024, 20.0);
  ASSERT_EQ(run_script({source_root() + "/pipelines/measure-recording.sh", "-g", "400", "-o", again, raw}, &err), 0)
      << err;
  const auto a = read_lines(live), b = read_lines(again);
  ASSERT_GE(a.size(), 2u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (const char* key : {"frames", "singles", "broken_count", "broken_pct_count", "first_pts_ns", "last_pts_ns"})
      EXPECT_EQ(json_field(a[i], key), json_field(b[i], key)) << "batch " << i << " field " << key;
  }
}

TEST(Recording, Mp4WhenX264encIsInstalled) {
  GstElementFactory* x264 = gst_element_factory_find("x264enc");
  if (!x264) GTEST_SKIP() << "x264enc (gstreamer1.0-plugins-ugly) is not installed";
  gst_object_unref(x264);
  const std::string dir = temp_dir();
  std::string err;
  ASSERT_EQ(run_script({source_root() + "/pipelines/record-annotated.sh", "-S", "-n", "20", "-o", dir + "/r.jsonl",
                        dir + "/annotated.mp4"},
                       &err),
            0)
      << err;
  GstElementFactory* h264dec = gst_element_factory_find("avdec_h264");
  if (!h264dec) GTEST_SKIP() << "no H.264 decoder (gstreamer1.0-libav) to read the clip back";
  gst_object_unref(h264dec);
  expect_clip(dir + "/annotated.mp4", 20, 1360, 1024, 20.0);
}

TEST(Recording, ScriptsRefuseBadArgumentsWithAMessage) {
  std::string err;
  EXPECT_EQ(run_script({source_root() + "/pipelines/record-annotated.sh", "-S", "clip.avi"}, &err), 2);
  EXPECT_NE(err.find(".webm or .mp4"), std::string::npos) << err;
  EXPECT_EQ(run_script({source_root() + "/pipelines/record-annotated.sh", "clip.webm"}, &err), 2);
  EXPECT_NE(err.find("-a ADDRESS or -S"), std::string::npos) << err;
  EXPECT_EQ(run_script({source_root() + "/pipelines/measure-camera.sh", "my-camera"}, &err), 2);
  EXPECT_NE(err.find("not an IPv4 address"), std::string::npos) << err;
  EXPECT_EQ(run_script({source_root() + "/pipelines/measure-recording.sh", "/nonexistent.mkv"}, &err), 1);
  EXPECT_NE(err.find("no such file"), std::string::npos) << err;
}

// A report file on a full disk: an element error naming the file, no crash.
TEST(Recording, ReportOnAFullDiskIsAnErrorNamingTheFile) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=30 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=100 "
      "report-location=/dev/full ! fakesink");
  EXPECT_NE(r.error.find("/dev/full"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("No space left"), std::string::npos) << r.error;
}
