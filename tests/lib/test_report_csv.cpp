#include "io/report_csv.h"

#include <gtest/gtest.h>

using namespace rice;

TEST(ReportCsv, HeaderAndRowWithNullsArraysAndQuoting) {
  const ReportFields f = {{"a", ReportValue::of(uint64_t{3})},
                          {"b", ReportValue::null_value()},
                          {"c", ReportValue::of(std::vector<double>{0.25, 0.5})},
                          {"d", ReportValue::of("x, \"y\"")},
                          {"e", ReportValue::of(true)}};
  EXPECT_EQ(csv_header(f), "a,b,c,d,e");
  EXPECT_EQ(csv_row(f), "3,,0.25;0.5,\"x, \"\"y\"\"\",true");
}

TEST(ReportCsv, BatchReportHasTheJsonFieldsInOrder) {
  BatchReport r;
  const ReportFields f = batch_report_fields(r);
  const std::string header = csv_header(f);
  EXPECT_EQ(header.rfind("batch,partial,frames,objects,singles,broken_count,broken_pct_count", 0), 0u) << header;
  EXPECT_NE(header.find("broken_pct_mass"), std::string::npos);
}
