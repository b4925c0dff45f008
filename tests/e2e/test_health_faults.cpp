// The rig self-checks against the faults ricesimsrc plays (docs/health.md):
// each fault raises its code within kStartWithin frames of its start and the
// code ends within kEndWithin frames of the fault's end, and no other code is
// raised; a clean run of 20,000 frames raises none. Frames of 320 x 240 at
// 12 px/mm (about 4 kernels each) keep the runs short; the checks smooth over
// kernels and frames, so larger frames respond at least as fast.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glib/gstdio.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {

constexpr guint64 kStart = 400, kEnd = 800, kFrames = 1100;
constexpr guint64 kStartWithin = 80;  // docs/health.md, "Response"
constexpr guint64 kEndWithin = 120;

struct Change {
  std::string code, state;
  guint64 frame;
};

std::vector<Change> run_health(const std::string& source_settings, guint64 frames) {
  const std::string description = "ricesimsrc width=320 height=240 num-buffers=" + std::to_string(frames) + " " +
                                  source_settings +
                                  " ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricehealth ! fakesink";
  RunResult r = run_pipeline(description, "rice-warning", 900 * GST_SECOND);
  EXPECT_EQ(r.error, "") << description;
  std::vector<Change> changes;
  for (const GstStructure* s : r.messages) {
    Change c;
    c.code = gst_structure_get_string(s, "code");
    c.state = gst_structure_get_string(s, "state");
    gst_structure_get_uint64(s, "frame", &c.frame);
    changes.push_back(c);
  }
  return changes;
}

struct FaultCase {
  const char* fault;
  const char* code;
};

class HealthFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(HealthFault, RaisesItsCodeOnceAfterTheStartAndEndsItAfterTheEnd) {
  const FaultCase& f = GetParam();
  const std::vector<Change> changes =
      run_health(std::string("seed=3 fault=") + f.fault + " fault-start-frame=" + std::to_string(kStart) +
                     " fault-end-frame=" + std::to_string(kEnd),
                 kFrames);
  std::string seen;
  for (const Change& c : changes) seen += c.code + " " + c.state + " " + std::to_string(c.frame) + "; ";
  // Exactly one start and one end, of this fault's code.
  ASSERT_EQ(changes.size(), 2u) << seen;
  EXPECT_EQ(changes[0].code, f.code) << seen;
  EXPECT_EQ(changes[0].state, "started") << seen;
  EXPECT_GE(changes[0].frame, kStart) << seen;
  EXPECT_LE(changes[0].frame, kStart + kStartWithin) << seen;
  EXPECT_EQ(changes[1].code, f.code) << seen;
  EXPECT_EQ(changes[1].state, "ended") << seen;
  EXPECT_GE(changes[1].frame, kEnd) << seen;
  EXPECT_LE(changes[1].frame, kEnd + kEndWithin) << seen;
  RecordProperty("started_after_frames", std::to_string(changes[0].frame - kStart));
  RecordProperty("ended_after_frames", std::to_string(changes[1].frame - kEnd));
}

INSTANTIATE_TEST_SUITE_P(Faults, HealthFault,
                         ::testing::Values(FaultCase{"glass-dirt", "glass_dirt"}, FaultCase{"defocus", "focus_drift"},
                                           FaultCase{"dim-light", "light_drift"},
                                           FaultCase{"dense-feed", "feed_dense"},
                                           FaultCase{"stopped-feed", "no_kernels"},
                                           FaultCase{"dropped-frames", "frame_drops"}),
                         [](const ::testing::TestParamInfo<FaultCase>& info) { return std::string(info.param.code); });

TEST(HealthClean, TwentyThousandFramesRaiseNoCondition) {
  const std::vector<Change> changes = run_health("seed=11", 20000);
  std::string seen;
  for (const Change& c : changes) seen += c.code + " " + c.state + " " + std::to_string(c.frame) + "; ";
  EXPECT_TRUE(changes.empty()) << seen;
}

}  // namespace

namespace {

TEST(HealthInBatchLines, EveryLineCarriesTheHealthObjectAndTheConditionsOfItsFrames) {
  // 600 frames at 20 fps in batches of 10 s (200 frames); the feed stops at frame 400 (after the references,
  // 300 singles, are known), so no_kernels is on from about frame 420: in batch 2 only.
  gchar* dir = g_dir_make_tmp("rice-health-XXXXXX", nullptr);
  ASSERT_NE(dir, nullptr);
  const std::string report = std::string(dir) + "/batches.jsonl";
  const RunResult r = run_pipeline(
      "ricesimsrc width=320 height=240 num-buffers=600 seed=3 fault=stopped-feed fault-start-frame=400 ! "
      "ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricehealth ! "
      "ricebatch batch-grains=0 batch-seconds=10 report-location=" +
      report + " ! fakesink");
  ASSERT_EQ(r.error, "");
  gchar* text = nullptr;
  ASSERT_TRUE(g_file_get_contents(report.c_str(), &text, nullptr, nullptr));
  std::vector<std::string> lines;
  for (gchar** l = g_strsplit(text, "\n", -1), **p = l; *p; ++p)
    if (**p) lines.push_back(*p);
  g_free(text);
  ASSERT_EQ(lines.size(), 3u);
  for (const std::string& line : lines) EXPECT_NE(line.find("\"health\":{\"frame\":"), std::string::npos) << line;
  EXPECT_EQ(lines[0].find("{\"code\":\"no_kernels\""), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].find("{\"code\":\"no_kernels\""), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("{\"code\":\"no_kernels\""), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("\"conditions\":[\"no_kernels\"]"), std::string::npos) << lines[2];
  g_unlink(report.c_str());
  g_rmdir(dir);
  g_free(dir);
}

}  // namespace

namespace {

TEST(HealthErrors, RicehealthNamesWhatMustRunUpstreamAndFaultsNeedTheSyntheticScene) {
  const RunResult no_singles =
      run_pipeline("ricesimsrc num-buffers=2 width=64 height=64 ! ricesegment ! ricehealth ! fakesink");
  EXPECT_NE(no_singles.error.find("ricesingles"), std::string::npos) << no_singles.error;
  const RunResult target = run_pipeline(
      "ricesimsrc num-buffers=2 width=64 height=64 scene=target fault=defocus ! ricesegment ! ricesingles ! "
      "ricehealth ! fakesink");
  EXPECT_NE(target.error.find("fault="), std::string::npos) << target.error;
  const RunResult empty_fault = run_pipeline(
      "ricesimsrc num-buffers=2 width=64 height=64 fault=defocus fault-start-frame=5 fault-end-frame=5 ! fakesink");
  EXPECT_NE(empty_fault.error.find("end_frame"), std::string::npos) << empty_fault.error;
}

}  // namespace
