// The simulator's truth summed over a batch, beside the chain's own figures
// (BatchReport holds only what the chain measured): the truth_* fields of a
// batch line when the stream came from the simulator.
#pragma once

#include "../core/object.h"
#include "../io/report_fields.h"
#include "frame_truth.h"

namespace rice::sim {

struct BatchTruth {
  FrameTruthCounts totals;
  double broken_pct_count = not_measured();             // over the true singles
  double broken_pct_mass = not_measured();
  double population_broken_pct_count = not_measured();  // over the population
  double population_broken_pct_mass = not_measured();
};

// Sums the truth of the frames a batch holds; close() gives the batch's
// figures and starts the next batch.
class BatchTruthAccumulator {
 public:
  void add(const FrameTruthCounts& frame);
  bool has_truth() const { return has_truth_; }  // a frame with truth was added since the last close
  BatchTruth close();

 private:
  bool has_truth_ = false;
  FrameTruthCounts totals_;
};

// Appends the truth_* fields (docs/reports.md) after the batch's own.
void append_truth_fields(ReportFields& fields, const BatchTruth& truth);

}  // namespace rice::sim
