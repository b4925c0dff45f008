#include "io/report_json.h"
#include "io/json_writer.h"

#include <gtest/gtest.h>

using namespace rice;

TEST(JsonWriter, QuotesAndEscapes) {
  EXPECT_EQ(json_quote("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
}

TEST(JsonWriter, NanIsNull) {
  JsonLineWriter w;
  w.field("a", std::nan("")).field("b", 1.5).field("c", true).field("d", static_cast<const char*>(nullptr));
  EXPECT_EQ(w.str(), "{\"a\":null,\"b\":1.5,\"c\":true,\"d\":null}");
}

TEST(ReportJson, ObjectLineHasContractFieldsAndNullsWhereUnmeasured) {
  ObjectRecord o;
  o.frame = 3;
  o.pts_ns = 150000000;
  o.id = 7;
  o.x = 10.25;
  o.y = 20.5;
  o.status = ObjectStatus::touching;
  EXPECT_EQ(object_record_to_json(o),
            "{\"frame\":3,\"pts_ns\":150000000,\"id\":7,\"x\":10.25,\"y\":20.5,\"status\":\"touching\","
            "\"length_mm\":null,\"width_mm\":null,\"area_mm2\":null,\"class\":null,\"p_broken\":null}");
  o.status = ObjectStatus::single;
  o.length_mm = 6.5;
  o.grain_class = GrainClass::head;
  o.p_broken = 0.0;
  const std::string s = object_record_to_json(o);
  EXPECT_NE(s.find("\"length_mm\":6.5"), std::string::npos);
  EXPECT_NE(s.find("\"class\":\"head\""), std::string::npos);
  EXPECT_NE(s.find("\"p_broken\":0"), std::string::npos);
}

TEST(ReportJson, BatchLineHasContractFields) {
  BatchReport r;
  r.batch = 2;
  r.partial = true;
  r.frames = 10;
  r.measured = 100;
  r.broken_count = 10;
  r.interval = binomial_interval(10, 100);
  r.broken_pct_count = r.interval.pct;
  r.threshold_mm = 4.95;
  const std::string s = batch_report_to_json(r);
  for (const char* f : {"\"batch\":2", "\"partial\":true", "\"frames\":10", "\"objects\":0", "\"singles\":100",
                        "\"broken_count\":10", "\"broken_pct_count\":10", "\"broken_pct_count_ci95\":5.9568",  // Wilson: (17.4366 - 5.5229) / 2
                        "\"head_length_settled\":true", "\"singles_max_length_mm\":0", "\"warnings\":[]",
                        "\"mean_length_mm\":null", "\"median_length_mm\":null", "\"threshold_mm\":4.95",
                        "\"first_pts_ns\":null", "\"last_pts_ns\":null"})
    EXPECT_NE(s.find(f), std::string::npos) << f << " missing in " << s;
  EXPECT_EQ(s.find("truth"), std::string::npos);
}

TEST(ReportJson, WarningsAreAnArrayOfCodeAndMessageObjects) {
  BatchReport r;
  r.checks.warnings = {{"few_singles", "Only 3 singles."}, {"mixed_lot", "Two \"groups\"."}};
  const std::string s = batch_report_to_json(r);
  EXPECT_NE(s.find("\"warnings\":[{\"code\":\"few_singles\",\"message\":\"Only 3 singles.\"},"
                   "{\"code\":\"mixed_lot\",\"message\":\"Two \\\"groups\\\".\"}]"),
            std::string::npos)
      << s;
}
