// ricebatch: batch lines, object lines, bus messages, EOS, bad paths.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <glib/gstdio.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
// ricebatch writes on its own thread (the streaming thread never waits for
// the disk): a line written "at once" reaches the file within moments.
std::vector<std::string> read_lines_when_written(const std::string& path, size_t lines_expected) {
  std::vector<std::string> lines;
  for (int attempt = 0; attempt < 500; ++attempt) {  // up to 5 s
    lines = read_lines(path);
    if (lines.size() >= lines_expected) break;
    g_usleep(10000);
  }
  return lines;
}
bool has(const std::string& line, const std::string& s) { return line.find(s) != std::string::npos; }

struct TempDir {
  std::string path;
  TempDir() {
    gchar* p = g_dir_make_tmp("ricebatch-XXXXXX", nullptr);
    path = p;
    g_free(p);
  }
  ~TempDir() {
    for (const char* f : {"/report.jsonl", "/grains.jsonl"}) g_remove((path + f).c_str());
    g_rmdir(path.c_str());
  }
};

// clump-area-mm2 27.8 (4,000 px at 12 px/mm): a touching pair of whole kernels (about 3,000 px) reaches the LWC test.
const char* kChain = "ricecalib pixels-per-mm=12 ! ricesegment clump-area-mm2=27.8 ! ricesingles ! ricelength ! riceclassify head-length-mm=6.6 ! ricebatch";
}  // namespace

TEST(RiceBatch, ClosesBatchesByCountAndReportsThePartialBatchAtEos) {
  TempDir dir;
  const std::string report = dir.path + "/report.jsonl", grains = dir.path + "/grains.jsonl";
  const std::string desc = std::string(kChain) + " batch-grains=2 report-location=" + report +
                           " grains-location=" + grains;
  GstHarness* h = gst_harness_new_parse(desc.c_str());
  gst_harness_set_src_caps_str(h, gray8_caps(400, 200).c_str());
  // Frame 0: a head kernel and a broken one (and a touching pair); frame 1: one head kernel.
  const cv::Mat f0 = draw_ellipses(400, 200, {{{60, 60}, {79, 24}, 0}, {{200, 60}, {48, 24}, 0},
                                              {{300, 150}, {79, 24}, 0}, {{300, 172}, {79, 24}, 0}});
  const cv::Mat f1 = draw_ellipses(400, 200, {{{100, 100}, {79, 24}, 45}});
  ASSERT_EQ(gst_harness_push(h, buffer_from_mat(f0, 0)), GST_FLOW_OK);
  ASSERT_EQ(gst_harness_push(h, buffer_from_mat(f1, GST_SECOND / 20)), GST_FLOW_OK);
  // The first batch closed after frame 0 (2 kernels) and is on disk without waiting for the end of stream.
  std::vector<std::string> lines = read_lines_when_written(report, 1);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(has(lines[0], "\"batch\":0"));
  EXPECT_TRUE(has(lines[0], "\"partial\":false"));
  EXPECT_TRUE(has(lines[0], "\"frames\":1"));
  EXPECT_TRUE(has(lines[0], "\"objects\":3"));
  EXPECT_TRUE(has(lines[0], "\"singles\":2"));
  EXPECT_TRUE(has(lines[0], "\"touching\":1"));
  EXPECT_TRUE(has(lines[0], "\"broken_count\":1"));
  EXPECT_TRUE(has(lines[0], "\"broken_pct_count\":50"));
  EXPECT_TRUE(has(lines[0], "\"threshold_mm\":4.95"));
  EXPECT_TRUE(has(lines[0], "\"first_pts_ns\":0"));
  ASSERT_TRUE(gst_harness_push_event(h, gst_event_new_eos()));
  lines = read_lines_when_written(report, 2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(has(lines[1], "\"batch\":1"));
  EXPECT_TRUE(has(lines[1], "\"partial\":true"));
  EXPECT_TRUE(has(lines[1], "\"singles\":1"));
  EXPECT_TRUE(has(lines[1], "\"broken_pct_count\":0"));
  EXPECT_TRUE(has(lines[1], "\"first_pts_ns\":50000000"));
  // One line per object of every frame, the touching one unmeasured.
  const std::vector<std::string> objects = read_lines(grains);
  ASSERT_EQ(objects.size(), 4u);
  int touching = 0;
  for (const std::string& l : objects) {
    EXPECT_TRUE(has(l, "\"frame\":"));
    if (has(l, "\"status\":\"touching\"")) {
      ++touching;
      EXPECT_TRUE(has(l, "\"length_mm\":null"));
      EXPECT_TRUE(has(l, "\"class\":null"));
    }
  }
  EXPECT_EQ(touching, 1);
  EXPECT_TRUE(has(objects[3], "\"frame\":1"));
  gst_harness_teardown(h);
}

TEST(RiceBatch, PostsBusMessagesWithTheSameFieldsAndTruth) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=10 seed=3 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch batch-grains=0 ! fakesink",
      "rice-batch");
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.messages.size(), 1u);
  const GstStructure* s = r.messages[0];
  gboolean partial = FALSE;
  guint64 singles = 0, truth_singles = 0, frames = 0;
  double pct = -1, ci = -1, truth_pct = -1;
  EXPECT_TRUE(gst_structure_get_boolean(s, "partial", &partial));
  EXPECT_TRUE(partial);
  EXPECT_TRUE(gst_structure_get_uint64(s, "frames", &frames));
  EXPECT_EQ(frames, 10u);
  EXPECT_TRUE(gst_structure_get_uint64(s, "singles", &singles));
  EXPECT_GT(singles, 100u);
  EXPECT_TRUE(gst_structure_get_double(s, "broken_pct_count", &pct));
  EXPECT_TRUE(gst_structure_get_double(s, "broken_pct_count_ci95", &ci));
  EXPECT_GT(ci, 0.0);
  EXPECT_TRUE(gst_structure_get_uint64(s, "truth_singles", &truth_singles));
  EXPECT_TRUE(gst_structure_get_double(s, "truth_broken_pct_count", &truth_pct));
  EXPECT_TRUE(gst_structure_has_field(s, "running-time"));
  EXPECT_TRUE(gst_structure_has_field(s, "median_length_mm"));
}

TEST(RiceBatch, UnwritableReportPathIsAnErrorNamingIt) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=1 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch report-location=/nonexistent-dir/report.jsonl ! fakesink");
  EXPECT_NE(r.error.find("/nonexistent-dir/report.jsonl"), std::string::npos) << r.error;
}

TEST(RiceBatch, NeedsRiceclassifyUpstream) {
  RunResult r = run_pipeline("ricesimsrc num-buffers=1 ! ricesegment ! ricesingles ! ricelength ! ricebatch ! fakesink");
  EXPECT_NE(r.error.find("riceclassify"), std::string::npos) << r.error;
}

TEST(RiceBatch, WritesCsvWithAHeaderRow) {
  TempDir dir;
  const std::string csv = dir.path + "/report.jsonl";  // removed by TempDir
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=6 seed=2 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch batch-grains=100 csv-location=" + csv + " ! fakesink");
  ASSERT_EQ(r.error, "");
  const std::vector<std::string> lines = read_lines(csv);
  ASSERT_GE(lines.size(), 3u);  // header + at least two batches
  EXPECT_EQ(lines[0].rfind("batch,partial,frames,objects,singles,broken_count,broken_pct_count", 0), 0u);
  EXPECT_EQ(lines[1].rfind("0,false,", 0), 0u) << lines[1];
}

TEST(RiceBatch, ReportsMassBandsHistogramAndRolling) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=8 seed=5 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch batch-grains=150 band-edges=0.5 histogram-bin-mm=0.5 rolling-batches=2 ! fakesink",
      "rice-batch");
  ASSERT_EQ(r.error, "");
  ASSERT_GE(r.messages.size(), 2u);
  const GstStructure* s = r.messages[1];
  double mass = -1;
  EXPECT_TRUE(gst_structure_get_double(s, "broken_pct_mass", &mass));
  EXPECT_GE(mass, 0.0);
  const GValue* bands = gst_structure_get_value(s, "band_pct_count");
  ASSERT_NE(bands, nullptr);
  EXPECT_EQ(gst_value_array_get_size(bands), 2u);  // one edge: two bands
  const GValue* hist = gst_structure_get_value(s, "length_histogram");
  ASSERT_NE(hist, nullptr);
  EXPECT_EQ(gst_value_array_get_size(hist), 24u);  // 12 mm in 0.5 mm bins
  guint64 rolling = 0, singles = 0, rolling_singles = 0;
  gst_structure_get_uint64(s, "rolling_batches", &rolling);
  gst_structure_get_uint64(s, "singles", &singles);
  gst_structure_get_uint64(s, "rolling_singles", &rolling_singles);
  EXPECT_EQ(rolling, 2u);
  EXPECT_GT(rolling_singles, singles);
  EXPECT_STREQ(gst_structure_get_string(s, "bias_correction"), "none");
}

TEST(RiceBatch, BayesWithoutAModelFileIsAnErrorAtStart) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=1 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch bias-correction=bayes ! fakesink");
  EXPECT_NE(r.error.find("visibility-model-file"), std::string::npos) << r.error;
  RunResult m = run_pipeline(
      "ricesimsrc num-buffers=1 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! "
      "ricebatch mass-model-file=/nonexistent/mass.yaml ! fakesink");
  EXPECT_NE(m.error.find("/nonexistent/mass.yaml"), std::string::npos) << m.error;
}

TEST(RiceBatch, RefusesNonsenseBandEdges) {
  GstElement* e = gst_element_factory_make("ricebatch", nullptr);
  g_object_set(e, "band-edges", "0.75,0.5", nullptr);
  gchar* edges = nullptr;
  g_object_get(e, "band-edges", &edges, nullptr);
  EXPECT_STREQ(edges, "0.25,0.5,0.75");
  g_free(edges);
  gst_object_unref(e);
}

// Batch warnings: each condition posts one GstMessage warning and one
// "rice-warning" element message (state "started") when it starts, and one
// "rice-warning" (state "ended") when it ends, not one per batch.
namespace {
struct PostedWarnings {
  std::vector<std::string> started, ended;  // "code@batch"
  int gst_warnings = 0;
  std::vector<std::string> warning_texts;
};
PostedWarnings collect_warnings(GstBus* bus) {
  PostedWarnings p;
  while (GstMessage* m = gst_bus_pop(bus)) {
    if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_WARNING) {
      GError* e = nullptr;
      gst_message_parse_warning(m, &e, nullptr);
      p.gst_warnings++;
      p.warning_texts.push_back(e ? e->message : "");
      if (e) g_error_free(e);
    } else if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ELEMENT &&
               gst_structure_has_name(gst_message_get_structure(m), "rice-warning")) {
      const GstStructure* s = gst_message_get_structure(m);
      guint64 batch = 0;
      gst_structure_get_uint64(s, "batch", &batch);
      const std::string entry = std::string(gst_structure_get_string(s, "code")) + "@" + std::to_string(batch);
      (std::string(gst_structure_get_string(s, "state")) == "started" ? p.started : p.ended).push_back(entry);
      EXPECT_TRUE(gst_structure_has_field(s, "running-time"));
      EXPECT_NE(gst_structure_get_string(s, "message"), nullptr);
    }
    gst_message_unref(m);
  }
  return p;
}
cv::Mat grid_of_kernels(int length_px) {
  std::vector<Ellipse> kernels;
  const int step = length_px + 20;
  for (int y : {40, 100, 160})
    for (int x = 20 + length_px / 2; x + length_px / 2 < 390; x += step) kernels.push_back({{double(x), double(y)}, {double(length_px), 24}, 0});
  return draw_ellipses(400, 200, kernels);
}
}  // namespace

TEST(RiceBatch, EachWarningIsPostedOnceWhenItStartsAndOnceWhenItEnds) {
  TempDir dir;
  const std::string report = dir.path + "/report.jsonl";
  const std::string desc = std::string(kChain) + " batch-grains=20 report-location=" + report;
  GstHarness* h = gst_harness_new_parse(desc.c_str());
  GstBus* bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  gst_harness_set_src_caps_str(h, gray8_caps(400, 200).c_str());
  // 4 mm kernels (48 px at 12 px/mm) under tau = 4.95 mm, four frames (two batches), then 6.6 mm ones.
  const cv::Mat short_kernels = grid_of_kernels(48), whole_kernels = grid_of_kernels(79);
  GstClockTime pts = 0;
  for (int i = 0; i < 6; ++i, pts += GST_SECOND / 20)
    ASSERT_EQ(gst_harness_push(h, buffer_from_mat(i < 4 ? short_kernels : whole_kernels, pts)), GST_FLOW_OK);
  ASSERT_TRUE(gst_harness_push_event(h, gst_event_new_eos()));  // drains: every message is posted
  const std::vector<std::string> lines = read_lines(report);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(has(lines[0], "{\"code\":\"all_below_threshold\",\"message\":\""));
  EXPECT_TRUE(has(lines[1], "\"code\":\"all_below_threshold\""));
  EXPECT_FALSE(has(lines[2], "all_below_threshold"));
  EXPECT_TRUE(has(lines[2], "\"head_length_settled\":true"));
  const PostedWarnings p = collect_warnings(bus);
  // all_below_threshold on in batches 0 and 1, off in batch 2; few_singles (20-odd < 2,000) on until the end.
  EXPECT_EQ(p.started, (std::vector<std::string>{"few_singles@0", "all_below_threshold@0"}));
  EXPECT_EQ(p.ended, (std::vector<std::string>{"all_below_threshold@2", "few_singles@2"}));
  EXPECT_EQ(p.gst_warnings, 2);  // one GstMessage warning per start
  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}
