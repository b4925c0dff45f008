#include "batch_truth.h"

namespace rice::sim {
namespace {

double pct(double part, double whole) { return whole > 0 ? 100.0 * part / whole : not_measured(); }

}  // namespace

void BatchTruthAccumulator::add(const FrameTruthCounts& t) {
  has_truth_ = true;
  totals_.singles += t.singles;
  totals_.broken += t.broken;
  totals_.singles_mass_mg += t.singles_mass_mg;
  totals_.broken_mass_mg += t.broken_mass_mg;
  totals_.population += t.population;
  totals_.population_broken += t.population_broken;
  totals_.population_mass_mg += t.population_mass_mg;
  totals_.population_broken_mass_mg += t.population_broken_mass_mg;
}

BatchTruth BatchTruthAccumulator::close() {
  BatchTruth b;
  b.totals = totals_;
  b.broken_pct_count = pct(static_cast<double>(totals_.broken), static_cast<double>(totals_.singles));
  b.broken_pct_mass = pct(totals_.broken_mass_mg, totals_.singles_mass_mg);
  b.population_broken_pct_count =
      pct(static_cast<double>(totals_.population_broken), static_cast<double>(totals_.population));
  b.population_broken_pct_mass = pct(totals_.population_broken_mass_mg, totals_.population_mass_mg);
  has_truth_ = false;
  totals_ = FrameTruthCounts{};
  return b;
}

void append_truth_fields(ReportFields& f, const BatchTruth& t) {
  f.push_back({"truth_singles", ReportValue::of(t.totals.singles)});
  f.push_back({"truth_broken_count", ReportValue::of(t.totals.broken)});
  f.push_back({"truth_broken_pct_count", ReportValue::of(t.broken_pct_count)});
  f.push_back({"truth_broken_pct_mass", ReportValue::of(t.broken_pct_mass)});
  f.push_back({"truth_population", ReportValue::of(t.totals.population)});
  f.push_back({"truth_population_broken_pct_count", ReportValue::of(t.population_broken_pct_count)});
  f.push_back({"truth_population_broken_pct_mass", ReportValue::of(t.population_broken_pct_mass)});
}

}  // namespace rice::sim
