// Turns the warnings of successive batches into the moments a condition
// starts and ends, so that a bus or a plant's alarm list hears of each once
// (an alarm that starts and ends once, GUIDE "Dashboards"), not once per batch.
#pragma once

#include <string>
#include <vector>

#include "batch_warnings.h"

namespace rice {

struct WarningChange {
  std::string code;
  std::string message;  // the batch's sentence when it started; the last one seen when it ended
  bool started = false; // false: ended
};

class WarningTracker {
 public:
  // The changes from the previous batch to this one: codes newly present
  // (started), then codes no longer present (ended), each in code order.
  std::vector<WarningChange> update(const std::vector<BatchWarning>& warnings);
  // Ends every active condition (end of stream).
  std::vector<WarningChange> end_all();
  bool active(const std::string& code) const;

 private:
  std::vector<BatchWarning> active_;  // as last seen
};

}  // namespace rice
