// Taking a batch line's "health" object as written and adding fields in
// front of a line, without a JSON library.
#include <gtest/gtest.h>

#include "io/json_object_fields.h"

using rice::json_prepend_fields;
using rice::json_top_level_value;

TEST(JsonTopLevelValue, FindsEachKindOfValueAsWritten) {
  const std::string line =
      R"({"batch":3,"name":"a \"q\" }","health":{"light":{"drift":0.1},"codes":["x","}"]},"h":[1,[2]],"ok":true})";
  EXPECT_EQ(json_top_level_value(line, "batch").value(), "3");
  EXPECT_EQ(json_top_level_value(line, "name").value(), R"("a \"q\" }")");
  EXPECT_EQ(json_top_level_value(line, "health").value(), R"({"light":{"drift":0.1},"codes":["x","}"]})");
  EXPECT_EQ(json_top_level_value(line, "h").value(), "[1,[2]]");
  EXPECT_EQ(json_top_level_value(line, "ok").value(), "true");
}

TEST(JsonTopLevelValue, AKeyOnlyNestedOrInsideAStringIsNotFound) {
  const std::string line = R"({"a":{"health":1},"b":"\"health\":2"})";
  EXPECT_FALSE(json_top_level_value(line, "health").has_value());
  EXPECT_FALSE(json_top_level_value("{}", "health").has_value());
  EXPECT_EQ(json_top_level_value(R"({ "health" : null })", "health").value(), "null");
}

TEST(JsonTopLevelValue, ALineThatIsNotAnObjectIsAnError) {
  EXPECT_THROW(json_top_level_value("[1,2]", "a"), std::invalid_argument);
  EXPECT_THROW(json_top_level_value(R"({"a":{"b":1})", "a"), std::invalid_argument);
  EXPECT_THROW(json_top_level_value(R"({"a":"open})", "a"), std::invalid_argument);
  EXPECT_THROW(json_top_level_value(R"({"a" 1})", "a"), std::invalid_argument);
}

TEST(JsonPrependFields, PutsTheFieldsFirstAndKeepsTheRestAsItWas) {
  EXPECT_EQ(json_prepend_fields(R"({"batch":0,"x":[1]})", R"({"stream_id":"s","line":"l-1"})"),
            R"({"stream_id":"s","line":"l-1","batch":0,"x":[1]})");
  EXPECT_EQ(json_prepend_fields("{}", R"({"a":1})"), R"({"a":1})");
  EXPECT_EQ(json_prepend_fields(R"({"b":2})", "{}"), R"({"b":2})");
  EXPECT_THROW(json_prepend_fields("nope", R"({"a":1})"), std::invalid_argument);
}
