#include "eval/json_line_reader.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "io/report_json.h"

using namespace rice;

TEST(JsonLineReader, ReadsEveryKindOfValue) {
  const JsonObject o = parse_json_line(R"({"a":1.5,"b":"x\"y","c":true,"d":null,"e":[1,null,-2e3],"f":false,"g":[]})");
  EXPECT_DOUBLE_EQ(json_number(o, "a"), 1.5);
  EXPECT_EQ(o.at("b").string, "x\"y");
  EXPECT_TRUE(o.at("c").boolean);
  EXPECT_EQ(o.at("d").kind, JsonValue::Kind::null);
  ASSERT_EQ(o.at("e").numbers.size(), 3u);
  EXPECT_TRUE(std::isnan(o.at("e").numbers[1]));
  EXPECT_DOUBLE_EQ(o.at("e").numbers[2], -2000.0);
  EXPECT_FALSE(o.at("f").boolean);
  EXPECT_TRUE(o.at("g").numbers.empty());
  EXPECT_TRUE(std::isnan(json_number(o, "missing")));
}

TEST(JsonLineReader, ReadsArraysOfFlatObjectsAsTheWarningsAre) {
  const JsonObject o = parse_json_line(
      R"({"warnings":[{"code":"few_singles","message":"Only 20, \"few\"."},{"code":"x","n":3}],"b":1,"w":[ ]})");
  const JsonValue& w = o.at("warnings");
  ASSERT_EQ(w.kind, JsonValue::Kind::object_array);
  ASSERT_EQ(w.objects.size(), 2u);
  EXPECT_EQ(w.objects[0].at("code"), "few_singles");
  EXPECT_EQ(w.objects[0].at("message"), "Only 20, \"few\".");
  EXPECT_EQ(w.objects[1].at("n"), "3");
  EXPECT_DOUBLE_EQ(json_number(o, "b"), 1.0);
  EXPECT_TRUE(o.at("w").numbers.empty());
  EXPECT_THROW(parse_json_line(R"({"w":[{"code":"x"})"), std::invalid_argument);
  EXPECT_THROW(parse_json_line(R"({"w":[{"code":{"nested":1}}]})"), std::invalid_argument);
}

TEST(JsonLineReader, ReadsBackWhatTheReportWriterWrites) {
  BatchReport r;
  r.batch = 4;
  r.measured = 10;
  r.broken_pct_count = 12.5;
  r.length_histogram = {1, 2, 3};
  const JsonObject o = parse_json_line(batch_report_to_json(r));
  EXPECT_DOUBLE_EQ(json_number(o, "batch"), 4);
  EXPECT_DOUBLE_EQ(json_number(o, "broken_pct_count"), 12.5);
  EXPECT_EQ(o.at("length_histogram").numbers, (std::vector<double>{1, 2, 3}));
}

TEST(JsonLineReader, RejectsBrokenLines) {
  EXPECT_THROW(parse_json_line("{\"a\":"), std::invalid_argument);
  EXPECT_THROW(parse_json_line("[1]"), std::invalid_argument);
  EXPECT_THROW(parse_json_line("{\"a\":1"), std::invalid_argument);
}

TEST(JsonLineReader, KeepsANestedObjectAsItsText) {
  // The batch line's health object holds arrays of strings and of objects, and braces inside strings.
  const std::string health = "{\"frame\":3,\"glass_dirt\":[{\"x\":1,\"y\":2}],\"conditions\":[\"a}\"]}";
  const rice::JsonObject o = rice::parse_json_line("{\"batch\":0,\"health\":" + health + ",\"broken_pct_count\":10}");
  ASSERT_EQ(o.at("health").kind, rice::JsonValue::Kind::object);
  EXPECT_EQ(o.at("health").string, health);
  EXPECT_DOUBLE_EQ(rice::json_number(o, "broken_pct_count"), 10.0);
  EXPECT_THROW(rice::parse_json_line("{\"health\":{\"frame\":3}"), std::invalid_argument);
}
