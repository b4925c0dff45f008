#include <gtest/gtest.h>

#include "sim/rig_fault.h"

using namespace rice::sim;

TEST(RigFault, NamesRoundTripAndUnknownNamesAreRefused) {
  for (RigFault f : {RigFault::none, RigFault::glass_dirt, RigFault::defocus, RigFault::dim_light,
                     RigFault::dense_feed, RigFault::stopped_feed, RigFault::dropped_frames})
    EXPECT_EQ(rig_fault_from_string(to_string(f)), f);
  EXPECT_THROW(rig_fault_from_string("smoke"), std::invalid_argument);
}

TEST(RigFault, ActiveFromStartUpToEnd) {
  RigFaultParams p;
  p.fault = RigFault::dim_light;
  p.start_frame = 10;
  p.end_frame = 20;
  EXPECT_DOUBLE_EQ(rig_fault_state(p, 9, {320, 240}, 12.0).light_scale, 1.0);
  EXPECT_DOUBLE_EQ(rig_fault_state(p, 10, {320, 240}, 12.0).light_scale, 0.7);
  EXPECT_DOUBLE_EQ(rig_fault_state(p, 19, {320, 240}, 12.0).light_scale, 0.7);
  EXPECT_DOUBLE_EQ(rig_fault_state(p, 20, {320, 240}, 12.0).light_scale, 1.0);
  p.fault = RigFault::stopped_feed;
  EXPECT_DOUBLE_EQ(rig_fault_state(p, 15, {320, 240}, 12.0).feed_scale, 0.0);
}

TEST(RigFault, DirtStaysPutInsideTheFrame) {
  RigFaultParams p;
  p.fault = RigFault::glass_dirt;
  const RigFaultState a = rig_fault_state(p, 5, {320, 240}, 12.0), b = rig_fault_state(p, 500, {320, 240}, 12.0);
  ASSERT_EQ(a.dirt.size(), 3u);
  for (size_t i = 0; i < a.dirt.size(); ++i) {
    EXPECT_EQ(a.dirt[i].centre_px, b.dirt[i].centre_px);
    EXPECT_DOUBLE_EQ(a.dirt[i].radius_px, 0.4 * 12.0);
    EXPECT_GE(a.dirt[i].centre_px.x, 24.0);
    EXPECT_LE(a.dirt[i].centre_px.x, 320.0 - 24.0);
  }
}

TEST(RigFault, DropsEveryNthFrameOfTheFault) {
  RigFaultParams p;
  p.fault = RigFault::dropped_frames;
  p.start_frame = 100;
  p.end_frame = 108;
  int dropped = 0;
  for (uint64_t f = 0; f < 200; ++f) dropped += frame_dropped(p, f);
  EXPECT_EQ(dropped, 2);  // 100 and 104
  EXPECT_TRUE(frame_dropped(p, 104));
  p.end_frame = 100;
  EXPECT_THROW(validate(p), std::invalid_argument);
}
