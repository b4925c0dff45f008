#include "warning_tracker.h"

#include <algorithm>

namespace rice {

namespace {
bool has_code(const std::vector<BatchWarning>& list, const std::string& code) {
  return std::any_of(list.begin(), list.end(), [&](const BatchWarning& w) { return w.code == code; });
}
}  // namespace

std::vector<WarningChange> WarningTracker::update(const std::vector<BatchWarning>& warnings) {
  std::vector<WarningChange> changes;
  for (const BatchWarning& w : warnings)
    if (!has_code(active_, w.code)) changes.push_back({w.code, w.message, true});
  for (const BatchWarning& w : active_)
    if (!has_code(warnings, w.code)) changes.push_back({w.code, w.message, false});
  active_ = warnings;
  return changes;
}

std::vector<WarningChange> WarningTracker::end_all() { return update({}); }

bool WarningTracker::active(const std::string& code) const { return has_code(active_, code); }

}  // namespace rice
