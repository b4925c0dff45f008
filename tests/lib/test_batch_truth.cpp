#include "sim/batch_truth.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

using namespace rice;
using namespace rice::sim;

TEST(BatchTruth, SumsItsFramesAndStartsAfreshAtClose) {
  BatchTruthAccumulator acc;
  EXPECT_FALSE(acc.has_truth());
  FrameTruthCounts a;
  a.singles = 6;
  a.broken = 1;
  FrameTruthCounts b;
  b.singles = 3;
  b.broken = 2;
  acc.add(a);
  acc.add(b);
  EXPECT_TRUE(acc.has_truth());
  const BatchTruth t = acc.close();
  EXPECT_EQ(t.totals.singles, 9u);
  EXPECT_NEAR(t.broken_pct_count, 100.0 * 3.0 / 9.0, 1e-12);
  EXPECT_TRUE(std::isnan(t.broken_pct_mass));  // no masses given
  EXPECT_FALSE(acc.has_truth());
  EXPECT_EQ(acc.close().totals.singles, 0u);
}

TEST(BatchTruth, PopulationByCountAndByMass) {
  BatchTruthAccumulator acc;
  FrameTruthCounts t;
  t.population = 40;
  t.population_broken = 4;
  t.population_mass_mg = 600;
  t.population_broken_mass_mg = 30;
  acc.add(t);
  const BatchTruth b = acc.close();
  EXPECT_NEAR(b.population_broken_pct_count, 10.0, 1e-12);
  EXPECT_NEAR(b.population_broken_pct_mass, 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(b.broken_pct_count));  // no singles
}

TEST(BatchTruth, AppendsTheTruthFieldsAfterTheBatchsOwn) {
  ReportFields fields = {{"batch", ReportValue::of(uint64_t{3})}};
  BatchTruth t;
  t.totals.singles = 10;
  t.totals.broken = 1;
  t.broken_pct_count = 10.0;
  append_truth_fields(fields, t);
  ASSERT_EQ(fields.size(), 8u);
  EXPECT_EQ(std::string(fields[0].name), "batch");
  EXPECT_EQ(std::string(fields[1].name), "truth_singles");
  EXPECT_EQ(fields[1].value.unsigned_integer, 10u);
  EXPECT_EQ(std::string(fields[3].name), "truth_broken_pct_count");
  EXPECT_DOUBLE_EQ(fields[3].value.real, 10.0);
  EXPECT_EQ(fields[4].value.kind, ReportValue::Kind::null);  // truth_broken_pct_mass unknown
}
