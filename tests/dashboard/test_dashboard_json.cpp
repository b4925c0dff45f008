#include <gtest/gtest.h>
#include <json-glib/json-glib.h>

#include <cmath>
#include <limits>

#include "dashboard_json.h"

using namespace rice_dashboard;

namespace {

// Parses text with json-glib (a reader independent of the writer) and
// returns the root object, failing the test if it is not strict JSON.
struct Parsed {
  JsonParser* parser = json_parser_new();
  ~Parsed() { g_object_unref(parser); }
  JsonObject* object(const std::string& text) {
    GError* error = nullptr;
    EXPECT_TRUE(json_parser_load_from_data(parser, text.c_str(), -1, &error)) << text;
    if (error) g_error_free(error);
    JsonNode* root = json_parser_get_root(parser);
    return root && JSON_NODE_HOLDS_OBJECT(root) ? json_node_get_object(root) : nullptr;
  }
};

LineState sample_line(const std::string& name) {
  LineState line;
  line.name = name;
  line.status = "offline";
  line.latest_batch_json = "{\"batch\":4,\"broken_pct_count\":12.5}";
  line.health_json = "{\"focus\":\"ok\"}";
  line.batches = 5;
  TrendPoint p;
  p.received_ms = 1700000000123;
  p.batch = 4;
  p.count_pct = 12.5;
  p.count_low = 10;
  p.count_high = 15.25;
  p.mass_pct = p.mass_low = p.mass_high = std::numeric_limits<double>::quiet_NaN();
  line.trend.push_back(p);
  return line;
}

}  // namespace

TEST(DashboardJson, LineNameWithMarkupAndQuotesSurvivesAsAString) {
  const std::string name = "<b>\"line-2\"</b> & 'co'";
  Parsed parsed;
  JsonObject* o = parsed.object(line_json(sample_line(name), true));
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(std::string(json_object_get_string_member(o, "name")), name);
  EXPECT_EQ(std::string(json_object_get_string_member(o, "status")), "offline");
  EXPECT_EQ(json_object_get_int_member(o, "batches"), 5);
  EXPECT_TRUE(json_object_get_null_member(o, "last_rejection"));
  EXPECT_EQ(json_object_get_int_member(json_object_get_object_member(o, "latest_batch"), "batch"), 4);
  EXPECT_EQ(std::string(json_object_get_string_member(json_object_get_object_member(o, "health"), "focus")), "ok");
  JsonArray* trend = json_object_get_array_member(o, "trend");
  ASSERT_EQ(json_array_get_length(trend), 1u);
  JsonArray* point = json_array_get_array_element(trend, 0);
  ASSERT_EQ(json_array_get_length(point), 8u);
  EXPECT_EQ(json_node_get_int(json_array_get_element(point, 0)), 1700000000123);  // ms, all digits kept
  EXPECT_DOUBLE_EQ(json_array_get_double_element(point, 4), 15.25);
  EXPECT_TRUE(JSON_NODE_HOLDS_NULL(json_array_get_element(point, 5)));  // NaN is null
}

TEST(DashboardJson, EmptyPartsAreNullAndEventsCarryTheAddedPoint) {
  LineState line;
  line.name = "l";
  Parsed parsed;
  JsonObject* o = parsed.object(line_event_json(line, nullptr));
  ASSERT_NE(o, nullptr);
  EXPECT_TRUE(json_object_get_null_member(o, "latest_batch"));
  EXPECT_TRUE(json_object_get_null_member(o, "health"));
  EXPECT_FALSE(json_object_has_member(o, "point"));
  EXPECT_FALSE(json_object_has_member(o, "trend"));
  const LineState full = sample_line("l");
  Parsed parsed2;
  o = parsed2.object(line_event_json(full, &full.trend.back()));
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(json_array_get_int_element(json_object_get_array_member(o, "point"), 1), 4);
}

TEST(DashboardJson, ApiAndSnapshotListEveryLineInNameOrder) {
  LineBook book;
  book.set_status("zeta", "online", 1);
  book.set_status("alpha", "offline", 2);
  Parsed parsed;
  JsonObject* o = parsed.object(api_lines_json(book));
  ASSERT_NE(o, nullptr);
  JsonArray* lines = json_object_get_array_member(o, "lines");
  ASSERT_EQ(json_array_get_length(lines), 2u);
  EXPECT_STREQ(json_object_get_string_member(json_array_get_object_element(lines, 0), "name"), "alpha");
  EXPECT_STREQ(json_object_get_string_member(json_array_get_object_element(lines, 1), "status"), "online");

  Parsed parsed2;
  o = parsed2.object(snapshot_json(book, BrokerState{"mqtt://127.0.0.1:1883", true, "connected"}, 42));
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(json_object_get_int_member(o, "now_ms"), 42);
  EXPECT_DOUBLE_EQ(json_object_get_double_member(o, "history_hours"), 8.0);
  EXPECT_TRUE(json_object_get_boolean_member(json_object_get_object_member(o, "broker"), "connected"));
  EXPECT_EQ(json_array_get_length(json_object_get_array_member(o, "lines")), 2u);
}

TEST(DashboardJson, EventDataCannotEndTheEventEarly) {
  EXPECT_EQ(sse_event("line", "{\"a\":1}"), "event: line\ndata: {\"a\":1}\n\n");
  // Every line break (LF or CR) starts a new data line; a blank line, which
  // would end the event, never appears before the end.
  EXPECT_EQ(sse_event("line", "a\nb\rc"), "event: line\ndata: a\ndata: b\ndata: c\n\n");
  EXPECT_EQ(sse_event("x", "a\n\nb"), "event: x\ndata: a\ndata: \ndata: b\n\n");
}
