#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "broker_message.h"

using namespace rice_dashboard;

namespace {

// The first batch line of docs/reports.md's example.
const char* kReportsExample =
    "{\"batch\":0,\"partial\":false,\"frames\":16,\"objects\":748,\"singles\":535,\"broken_count\":60,"
    "\"broken_pct_count\":11.21495,\"broken_pct_count_ci95\":2.728486,\"broken_pct_count_wilson_low\":8.812828,"
    "\"broken_pct_count_wilson_high\":14.17008,\"mean_length_mm\":6.271363,\"median_length_mm\":6.653726,"
    "\"threshold_mm\":4.95,\"first_pts_ns\":0,\"last_pts_ns\":750000000,\"touching\":11,\"edge\":142,\"clump\":60,"
    "\"dust\":0,\"truth_singles\":536,\"truth_broken_count\":61,\"truth_broken_pct_count\":11.3806}";

std::string refusal(const std::string& payload) {
  try {
    decode_batch(payload);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(BrokerMessage, ReadsTheFiguresOfADocumentedBatchLine) {
  const BatchMessage m = decode_batch(kReportsExample);
  EXPECT_EQ(m.batch, 0);
  EXPECT_EQ(m.stream_id, "");
  EXPECT_DOUBLE_EQ(m.point.count_pct, 11.21495);
  EXPECT_DOUBLE_EQ(m.point.count_low, 8.812828);
  EXPECT_DOUBLE_EQ(m.point.count_high, 14.17008);
  EXPECT_TRUE(std::isnan(m.point.mass_pct));  // this line has no mass figures
  EXPECT_TRUE(std::isnan(m.point.mass_low));
  EXPECT_NE(m.json.find("\"singles\":535"), std::string::npos);
}

TEST(BrokerMessage, ReadsStreamIdAndMassInterval) {
  const BatchMessage m = decode_batch(
      "{\"batch\":7,\"stream_id\":\"host-1234-5\",\"line\":\"l\",\"broken_pct_mass\":9.5,"
      "\"broken_pct_mass_ci95_low\":8,\"broken_pct_mass_ci95_high\":11.25,\"broken_pct_count\":null}");
  EXPECT_EQ(m.batch, 7);
  EXPECT_EQ(m.stream_id, "host-1234-5");
  EXPECT_DOUBLE_EQ(m.point.mass_pct, 9.5);
  EXPECT_DOUBLE_EQ(m.point.mass_low, 8.0);  // an integer in the JSON
  EXPECT_DOUBLE_EQ(m.point.mass_high, 11.25);
  EXPECT_TRUE(std::isnan(m.point.count_pct));
  EXPECT_EQ(decode_batch("{\"batch\":1,\"stream_id\":42}").stream_id, "42");
}

TEST(BrokerMessage, FallsBackToValuePlusMinusHalfWidthClippedAtZero) {
  const BatchMessage m = decode_batch(
      "{\"batch\":3,\"broken_pct_mass\":2.0,\"broken_pct_mass_ci95\":3.0,"
      "\"broken_pct_count\":99.0,\"broken_pct_count_ci95\":2.5}");
  EXPECT_DOUBLE_EQ(m.point.mass_low, 0.0);
  EXPECT_DOUBLE_EQ(m.point.mass_high, 5.0);
  EXPECT_DOUBLE_EQ(m.point.count_low, 96.5);
  EXPECT_DOUBLE_EQ(m.point.count_high, 100.0);
}

TEST(BrokerMessage, ReencodesOnOneLineOfStrictJson) {
  // Newlines, a nested object and json-glib's lenient single quotes come out
  // as one line of standard JSON that keeps every value.
  const BatchMessage m = decode_batch("{\n  \"batch\": 2,\n  \"health\": {\"focus\": 1.5},\n  'x': 'a<b>'\n}");
  EXPECT_EQ(m.json.find('\n'), std::string::npos);
  EXPECT_EQ(m.json, "{\"batch\":2,\"health\":{\"focus\":1.5},\"x\":\"a<b>\"}");
}

TEST(BrokerMessage, RefusesWhatIsNotABatchLineAndSaysWhy) {
  EXPECT_NE(refusal("batch 3").find("not JSON"), std::string::npos);
  EXPECT_NE(refusal("[1,2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(refusal("{\"singles\":3}").find("\"batch\""), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1.5}").find("\"batch\""), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":-1}").find("\"batch\""), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1,\"x\":1e400}").find("out of range"), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1,\"stream_id\":[1]}").find("stream_id"), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1,\"s\":\"\xC3\x28\"}").find("UTF-8"), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1} {\"batch\":2}").find("more follows"), std::string::npos);
  EXPECT_NE(refusal("{\"batch\":1,\"s\":\"}\"} {}").find("more follows"), std::string::npos);
  EXPECT_NO_THROW(decode_batch("{\"batch\":1,\"s\":\"} {\\\"\"}\n"));
  EXPECT_NE(refusal(std::string(kMaxJsonBytes + 1, ' ')).find("more than"), std::string::npos);
  EXPECT_NE(refusal("").find("batch message"), std::string::npos);
}

TEST(BrokerMessage, HealthIsAnyObject) {
  const HealthMessage plain = decode_health("{ \"glass_dirt\": [ {\"x\": 1, \"y\": 2} ], \"ok\": true }");
  EXPECT_EQ(plain.json, "{\"glass_dirt\":[{\"x\":1,\"y\":2}],\"ok\":true}");
  EXPECT_EQ(plain.stream_id, "");  // no identity: never taken for a duplicate
  EXPECT_EQ(plain.batch, -1);
  EXPECT_THROW(decode_health("\"fine\""), std::invalid_argument);
  EXPECT_THROW(decode_health("{"), std::invalid_argument);
}

TEST(BrokerMessage, HealthFromRicepublishCarriesItsStreamAndBatch) {
  const HealthMessage h = decode_health("{\"stream_id\":\"s-1\",\"line\":\"l\",\"batch\":7,\"codes\":[]}");
  EXPECT_EQ(h.stream_id, "s-1");
  EXPECT_EQ(h.batch, 7);
  EXPECT_EQ(h.json, "{\"stream_id\":\"s-1\",\"line\":\"l\",\"batch\":7,\"codes\":[]}");
  EXPECT_THROW(decode_health("{\"stream_id\":[1],\"batch\":7}"), std::invalid_argument);
  EXPECT_THROW(decode_health("{\"stream_id\":\"s\",\"batch\":-2}"), std::invalid_argument);
  EXPECT_THROW(decode_health("{\"stream_id\":\"s\",\"batch\":\"7\"}"), std::invalid_argument);
}

TEST(BrokerMessage, StatusIsShortPlainText) {
  EXPECT_EQ(decode_status("online"), "online");
  EXPECT_EQ(decode_status(" offline\r\n"), "offline");
  EXPECT_EQ(decode_status(""), "");
  EXPECT_THROW(decode_status(std::string(kMaxStatusBytes + 1, 'a')), std::invalid_argument);
  EXPECT_THROW(decode_status("on\x1bline"), std::invalid_argument);
  EXPECT_THROW(decode_status("\xFF"), std::invalid_argument);
}

TEST(BrokerMessage, ImageMustStartLikeAJpeg) {
  EXPECT_NO_THROW(check_jpeg(std::string("\xFF\xD8\xFF\xE0", 4)));
  EXPECT_THROW(check_jpeg("<html>"), std::invalid_argument);
  EXPECT_THROW(check_jpeg(""), std::invalid_argument);
  EXPECT_THROW(check_jpeg(std::string("\x89PNG", 4)), std::invalid_argument);
}

TEST(BrokerMessage, NumbersComeBackAsWritten) {
  // 11.2 is not exact in binary; it must not come back as 11.199999999999999.
  EXPECT_EQ(decode_batch("{\"batch\":1,\"a\":11.2,\"b\":0.1,\"c\":-3,\"d\":1e-7,\"e\":true,\"f\":null}").json,
            "{\"batch\":1,\"a\":11.2,\"b\":0.1,\"c\":-3,\"d\":1e-07,\"e\":true,\"f\":null}");
  // Duplicate keys: json-glib keeps the last; the text has one.
  EXPECT_EQ(decode_batch("{\"batch\":1,\"batch\":2}").batch, 2);
}
