#include <gtest/gtest.h>

#include "line_state.h"

using namespace rice_dashboard;

namespace {

BatchMessage batch(const std::string& stream, int64_t number, double count_pct = 10.0) {
  BatchMessage m;
  m.stream_id = stream;
  m.batch = number;
  m.json = "{\"batch\":" + std::to_string(number) + "}";
  m.point.count_pct = count_pct;
  return m;
}

HealthMessage health(const std::string& stream, int64_t number, const std::string& json) {
  HealthMessage h;
  h.stream_id = stream;
  h.batch = number;
  h.json = json;
  return h;
}

constexpr int64_t kHourMs = 3600 * 1000;

}  // namespace

TEST(LineBook, DropsABatchSeenBeforeOnTheSameStream) {
  LineBook book;
  EXPECT_EQ(book.add_batch("l1", batch("s1", 0), 1000), LineBook::Outcome::added);
  EXPECT_EQ(book.add_batch("l1", batch("s1", 1), 2000), LineBook::Outcome::added);
  EXPECT_EQ(book.add_batch("l1", batch("s1", 0), 3000), LineBook::Outcome::duplicate);  // a replay
  EXPECT_EQ(book.add_batch("l1", batch("s2", 0), 4000), LineBook::Outcome::added);      // a restarted pipeline
  EXPECT_EQ(book.add_batch("l2", batch("s1", 0), 5000), LineBook::Outcome::added);      // another line
  const LineState* l1 = book.find("l1");
  ASSERT_NE(l1, nullptr);
  EXPECT_EQ(l1->batches, 3u);
  EXPECT_EQ(l1->duplicates, 1u);
  ASSERT_EQ(l1->trend.size(), 3u);
  EXPECT_EQ(l1->trend[0].batch, 0);
  EXPECT_EQ(l1->trend[1].batch, 1);
  EXPECT_EQ(l1->trend[2].received_ms, 4000);
  EXPECT_EQ(l1->latest_batch_json, "{\"batch\":0}");
  EXPECT_EQ(l1->last_message_ms, 4000);
}

TEST(LineBook, KeepsEveryBatchWithoutStreamId) {
  LineBook book;
  EXPECT_EQ(book.add_batch("l", batch("", 0), 1), LineBook::Outcome::added);
  EXPECT_EQ(book.add_batch("l", batch("", 0), 2), LineBook::Outcome::added);
  EXPECT_EQ(book.find("l")->batches, 2u);
}

TEST(LineBook, ForgetsTheOldestKeysBeyondItsBound) {
  LineBookLimits limits;
  limits.dedup_keys = 2;
  LineBook book(limits);
  book.add_batch("l", batch("s", 0), 1);
  book.add_batch("l", batch("s", 1), 2);
  book.add_batch("l", batch("s", 2), 3);  // key (s, 0) forgotten
  EXPECT_EQ(book.add_batch("l", batch("s", 2), 4), LineBook::Outcome::duplicate);
  EXPECT_EQ(book.add_batch("l", batch("s", 0), 5), LineBook::Outcome::added);
}

TEST(LineBook, ExpiresTrendPointsOlderThanTheWindow) {
  LineBookLimits limits;
  limits.history_hours = 8;
  LineBook book(limits);
  book.add_batch("l", batch("s", 0), 0);
  book.add_batch("l", batch("s", 1), 1 * kHourMs);
  book.add_batch("l", batch("s", 2), 9 * kHourMs);
  // At 9 h the window starts at 1 h: the point at 0 h goes, the one at 1 h stays.
  EXPECT_EQ(book.expire(9 * kHourMs), 1u);
  ASSERT_EQ(book.find("l")->trend.size(), 2u);
  EXPECT_EQ(book.find("l")->trend.front().batch, 1);
  EXPECT_EQ(book.expire(9 * kHourMs + 1), 1u);
  EXPECT_EQ(book.find("l")->trend.size(), 1u);
  EXPECT_EQ(book.find("l")->batches, 3u);  // counts are not history
}

TEST(LineBook, KeepsAtMostMaxPointsPerLine) {
  LineBookLimits limits;
  limits.max_points = 3;
  LineBook book(limits);
  for (int i = 0; i < 5; ++i) book.add_batch("l", batch("s", i), i);
  ASSERT_EQ(book.find("l")->trend.size(), 3u);
  EXPECT_EQ(book.find("l")->trend.front().batch, 2);
}

TEST(LineBook, RefusesLinesBeyondItsLimit) {
  LineBookLimits limits;
  limits.max_lines = 2;
  LineBook book(limits);
  EXPECT_EQ(book.set_status("a", "online", 1), LineBook::Outcome::added);
  EXPECT_EQ(book.set_status("b", "online", 1), LineBook::Outcome::added);
  EXPECT_EQ(book.set_status("c", "online", 1), LineBook::Outcome::refused_line);
  EXPECT_EQ(book.add_batch("c", batch("s", 0), 1), LineBook::Outcome::refused_line);
  EXPECT_EQ(book.set_status("a", "offline", 2), LineBook::Outcome::added);  // known lines go on
  EXPECT_EQ(book.lines().size(), 2u);
  EXPECT_EQ(book.find("c"), nullptr);
}

TEST(LineBook, KeepsStatusHealthImageAndRejections) {
  LineBook book;
  EXPECT_EQ(book.find("l"), nullptr);
  book.set_status("l", "online", 1);
  EXPECT_EQ(book.find("l")->status, "online");
  book.set_status("l", "", 2);  // a cleared retained status
  EXPECT_EQ(book.find("l")->status, "unknown");
  book.set_health("l", health("", -1, "{\"a\":1}"), 3);
  EXPECT_EQ(book.find("l")->health_json, "{\"a\":1}");
  EXPECT_EQ(book.find("l")->image_version, 0u);
  book.set_image("l", "\xFF\xD8\xFF", 4);
  book.set_image("l", "\xFF\xD8\xFF\x01", 5);
  EXPECT_EQ(book.find("l")->image_version, 2u);
  EXPECT_EQ(book.find("l")->image_jpeg, "\xFF\xD8\xFF\x01");
  book.reject("l", "batch: not JSON", 6);
  EXPECT_EQ(book.find("l")->rejected, 1u);
  EXPECT_EQ(book.find("l")->last_rejection, "batch: not JSON");
  EXPECT_EQ(book.find("l")->last_message_ms, 6);
  EXPECT_EQ(book.find("l")->batches, 0u);
}

TEST(LineBook, ALateBatchJoinsTheTrendButDoesNotReplaceTheLatest) {
  LineBook book;
  book.add_batch("l", batch("s1", 5), 1);
  book.add_batch("l", batch("s1", 7), 2);
  // Batch 6 was missed and comes with ricepublish's resend after a reconnection.
  EXPECT_EQ(book.add_batch("l", batch("s1", 6), 3), LineBook::Outcome::added);
  EXPECT_EQ(book.find("l")->latest_batch_json, "{\"batch\":7}");
  EXPECT_EQ(book.find("l")->trend.size(), 3u);
  EXPECT_EQ(book.find("l")->batches, 3u);
  // A restarted pipeline (new stream) replaces it; a late line of the old run then does not.
  book.add_batch("l", batch("s2", 0), 4);
  EXPECT_EQ(book.find("l")->latest_batch_json, "{\"batch\":0}");
  EXPECT_EQ(book.add_batch("l", batch("s1", 8), 5), LineBook::Outcome::added);
  EXPECT_EQ(book.find("l")->latest_batch_json, "{\"batch\":0}");
  book.add_batch("l", batch("s2", 1), 6);
  EXPECT_EQ(book.find("l")->latest_batch_json, "{\"batch\":1}");
}

TEST(LineBook, HealthIsDeduplicatedByStreamAndBatchAndALateOneIsNotShown) {
  LineBook book;
  EXPECT_EQ(book.set_health("l", health("s1", 3, "{\"b\":3}"), 1), LineBook::Outcome::added);
  EXPECT_EQ(book.set_health("l", health("s1", 4, "{\"b\":4}"), 2), LineBook::Outcome::added);
  // The resend after a reconnection: both again, as duplicates; the shown one stays.
  EXPECT_EQ(book.set_health("l", health("s1", 3, "{\"b\":3}"), 3), LineBook::Outcome::duplicate);
  EXPECT_EQ(book.set_health("l", health("s1", 4, "{\"b\":4}"), 4), LineBook::Outcome::duplicate);
  EXPECT_EQ(book.find("l")->health_json, "{\"b\":4}");
  // One missed before, arriving late: received, not shown over the newer one.
  EXPECT_EQ(book.set_health("l", health("s1", 2, "{\"b\":2}"), 5), LineBook::Outcome::added);
  EXPECT_EQ(book.find("l")->health_json, "{\"b\":4}");
  // Without an identity (another publisher): always shown.
  book.set_health("l", health("", -1, "{\"x\":1}"), 6);
  EXPECT_EQ(book.find("l")->health_json, "{\"x\":1}");
  book.set_health("l", health("", -1, "{\"x\":1}"), 7);
  EXPECT_EQ(book.find("l")->health_json, "{\"x\":1}");
}
