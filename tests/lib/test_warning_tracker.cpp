#include "stats/warning_tracker.h"

#include <gtest/gtest.h>

using namespace rice;

TEST(WarningTracker, ReportsAConditionOnceWhenItStartsAndOnceWhenItEnds) {
  WarningTracker t;
  const BatchWarning few{"few_singles", "few"}, rejected{"most_rejected", "rejected"};
  std::vector<WarningChange> c = t.update({few});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].code, "few_singles");
  EXPECT_TRUE(c[0].started);
  EXPECT_TRUE(t.update({few}).empty());  // still on: nothing new
  c = t.update({few, rejected});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].code, "most_rejected");
  EXPECT_TRUE(c[0].started);
  c = t.update({rejected});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].code, "few_singles");
  EXPECT_FALSE(c[0].started);
  EXPECT_TRUE(t.active("most_rejected"));
  EXPECT_FALSE(t.active("few_singles"));
}

TEST(WarningTracker, EndAllEndsWhatIsActive) {
  WarningTracker t;
  t.update({{"mixed_lot", "m"}});
  const std::vector<WarningChange> c = t.end_all();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].code, "mixed_lot");
  EXPECT_FALSE(c[0].started);
  EXPECT_TRUE(t.end_all().empty());
}
