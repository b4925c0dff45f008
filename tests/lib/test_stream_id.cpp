// A run's stream id: the UUID version 4 layout, and different every time.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "io/stream_id.h"

TEST(StreamId, HasTheLayoutOfARandomUuid) {
  const std::regex uuid4("[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}");
  for (int i = 0; i < 20; ++i) {
    const std::string id = rice::make_stream_id();
    EXPECT_TRUE(std::regex_match(id, uuid4)) << id;
  }
}

TEST(StreamId, TwoRunsNeverShareOne) {
  std::set<std::string> ids;
  for (int i = 0; i < 1000; ++i) ids.insert(rice::make_stream_id());
  EXPECT_EQ(ids.size(), 1000u);  // 122 random bits: a collision is as good as impossible
}
