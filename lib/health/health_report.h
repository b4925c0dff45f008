// The health object of a batch line and the health codes in its warnings
// (docs/reports.md, "Health"): what ricebatch adds to each line from the
// per-frame figures ricehealth attached.
#pragma once

#include <string>
#include <vector>

#include "../io/report_fields.h"
#include "rig_health.h"

namespace rice {

// The figures as one JSON object (schema: docs/reports.md, "Health"); NaN
// figures are null.
std::string health_to_json(const FrameHealth& health);

// Gathers the frames of one batch: the latest figures, and every health
// condition that was on in any of its frames (a fault that came and went
// inside a batch still marks it), with the last sentence seen.
class HealthBatchSummary {
 public:
  void add(const FrameHealth& frame);
  bool empty() const { return frames_ == 0; }
  const FrameHealth& latest() const { return latest_; }
  const std::vector<BatchWarning>& conditions() const { return conditions_; }
  void clear();

 private:
  uint64_t frames_ = 0;
  FrameHealth latest_;
  std::vector<BatchWarning> conditions_;  // in order of first appearance
};

// Adds the summary to a batch line's fields: "health" (the latest figures'
// object; null when no frame of the batch carried health figures) and the
// conditions appended to "warnings" (after the batch's own codes).
void append_health_fields(ReportFields& fields, const HealthBatchSummary& summary);

}  // namespace rice
