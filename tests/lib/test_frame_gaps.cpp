#include <gtest/gtest.h>

#include "health/frame_gaps.h"

using rice::FrameGapDetector;
using rice::FrameGapParams;

TEST(FrameGaps, CountsGapsInTheCounter) {
  FrameGapDetector d(FrameGapParams{3});
  EXPECT_EQ(d.update(0, -1, -1), 0u);
  EXPECT_EQ(d.update(1, -1, -1), 0u);
  EXPECT_EQ(d.update(4, -1, -1), 2u);
  EXPECT_EQ(d.dropped_total(), 2u);
  EXPECT_EQ(d.dropped_recent(), 2u);
  d.update(5, -1, -1);
  d.update(6, -1, -1);
  EXPECT_EQ(d.dropped_recent(), 2u);  // frames 4, 5, 6: the gap before 4 is still in the window
  d.update(7, -1, -1);
  EXPECT_EQ(d.dropped_recent(), 0u);
  EXPECT_EQ(d.dropped_total(), 2u);
}

TEST(FrameGaps, CountsGapsInTimestampsWhenTheCounterHasNone) {
  const int64_t ms = 1000000;
  FrameGapDetector d;
  EXPECT_EQ(d.update(-1, 0, 50 * ms), 0u);
  EXPECT_EQ(d.update(-1, 50 * ms, 50 * ms), 0u);
  EXPECT_EQ(d.update(-1, 70 * ms + 50 * ms, 50 * ms), 0u);  // 1.4 intervals: jitter, not a loss
  EXPECT_EQ(d.update(-1, 270 * ms, 50 * ms), 2u);           // 150 ms: 3 intervals, 2 lost
  // Without durations, the shortest step seen is the interval.
  FrameGapDetector e;
  e.update(-1, 0, -1);
  e.update(-1, 40 * ms, -1);
  EXPECT_EQ(e.update(-1, 200 * ms, -1), 3u);
}

TEST(FrameGaps, TheLargerOfCounterAndTimestampAndNoGapBackwards) {
  const int64_t ms = 1000000;
  FrameGapDetector d;
  d.update(10, 0, 50 * ms);
  EXPECT_EQ(d.update(11, 200 * ms, 50 * ms), 3u);  // a source that numbers what it delivers
  EXPECT_EQ(d.update(0, 0, 50 * ms), 0u);          // restarted
  EXPECT_THROW(FrameGapDetector(FrameGapParams{0}), std::invalid_argument);
}
