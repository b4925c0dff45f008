// The rig self-checks against the faults ricesimsrc plays (docs/health.md):
// each fault raises its code within kStartWithin frames of its start and the
// code ends within kEndWithin frames of the fault's end, and no other code is
// raised; a clean run of 20,000 frames raises none. Frames of 320 x 240 at
// 12 px/mm (about 4 kernels each) keep the runs short; the checks smooth over
// kernels and frames, so larger frames respond at least as fast.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gst_test_support.h"

using namespace rice_test;

namespace {

constexpr guint64 kStart = 400, kEnd = 800, kFrames = 1100;
constexpr guint64 kStartWithin = 60;  // docs/health.md, "Response"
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
