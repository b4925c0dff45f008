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

TEST(ReportCsv, WarningsAreTheirCodesSeparatedBySemicolons) {
  BatchReport r;
  r.checks.warnings = {{"few_singles", "Only 3 singles."}, {"most_rejected", "Most, rejected."}};
  const ReportFields f = batch_report_fields(r);
  const std::string header = csv_header(f), row = csv_row(f);
  // The column of "warnings" in the header holds "few_singles;most_rejected" in the row.
  size_t column = 0;
  for (size_t i = 0, start = 0; i <= header.size(); ++i)
    if (i == header.size() || header[i] == ',') {
      if (header.substr(start, i - start) == "warnings") break;
      ++column;
      start = i + 1;
    }
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : row) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  ASSERT_LT(column, cells.size());
  EXPECT_EQ(cells[column], "few_singles;most_rejected");
}
