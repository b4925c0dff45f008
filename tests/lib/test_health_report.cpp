#include <gtest/gtest.h>

#include <cmath>

#include "health/health_report.h"
#include "io/report_json.h"

namespace {
rice::FrameHealth figures(uint64_t frame, std::vector<rice::BatchWarning> warnings) {
  rice::FrameHealth h;
  h.frame = frame;
  h.background_level = 14.5;
  h.background_reference = NAN;
  h.glass_dirt = {{10.5, 20.25}};
  h.warnings = std::move(warnings);
  return h;
}
}  // namespace

TEST(HealthReport, JsonCarriesTheFiguresWithNullForUnknown) {
  const std::string json = rice::health_to_json(figures(7, {{"glass_dirt", "clean it"}}));
  EXPECT_NE(json.find("\"frame\":7"), std::string::npos) << json;
  EXPECT_NE(json.find("\"background_level\":14.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"background_reference\":null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"glass_dirt\":[{\"x\":10.5,\"y\":20.25}]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"conditions\":[\"glass_dirt\"]"), std::string::npos) << json;
}

TEST(HealthReport, ABatchCarriesEveryConditionOfItsFramesAndTheLatestFigures) {
  rice::HealthBatchSummary s;
  s.add(figures(1, {{"light_drift", "first"}}));
  s.add(figures(2, {}));
  s.add(figures(3, {{"frame_drops", "lost"}, {"light_drift", "second"}}));
  rice::ReportFields fields = {{"batch", rice::ReportValue::of(uint64_t{0})},
                               {"warnings", rice::ReportValue::of(std::vector<rice::BatchWarning>{{"few_singles", "x"}})}};
  rice::append_health_fields(fields, s);
  const std::string line = rice::to_json_line(fields);
  EXPECT_NE(line.find("{\"code\":\"few_singles\",\"message\":\"x\"},{\"code\":\"light_drift\",\"message\":\"second\"},"
                      "{\"code\":\"frame_drops\",\"message\":\"lost\"}"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("\"health\":{\"frame\":3,"), std::string::npos) << line;
  s.clear();
  rice::ReportFields empty = {{"warnings", rice::ReportValue::of(std::vector<rice::BatchWarning>{})}};
  rice::append_health_fields(empty, s);
  EXPECT_EQ(rice::to_json_line(empty), "{\"warnings\":[],\"health\":null}");
}
