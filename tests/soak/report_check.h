// Checks ricebatch's report files line by line, for the soak run and the
// fault tests: every line must parse whole, batch numbers must run 0, 1, 2,
// ... without a gap, and only the last batch may be partial. What each file
// held is returned, so that callers can compare files with each other (the
// object lines against the batches' "objects" counts).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rice_soak {

struct ReportCheck {
  std::vector<std::string> problems;  // empty: the file is sound
  uint64_t lines = 0;                 // complete lines read
  uint64_t batches = 0;               // batch lines (JSON) or rows (CSV)
  bool last_partial = false;          // the last batch is the one cut short by end of stream
  uint64_t frames = 0;                // sum of the batches' "frames"
  uint64_t objects = 0;               // sum of the batches' "objects"
  int64_t last_frame = -1;            // object lines: the highest frame index seen
};

// The batch report (report-location): one JSON object per line.
ReportCheck check_batch_report(const std::string& path);
// The object report (grains-location): one JSON object per line, frames in order.
ReportCheck check_object_report(const std::string& path);
// The batch CSV (csv-location): a header, then one row per batch with as many cells.
ReportCheck check_batch_csv(const std::string& path);

// Object lines fed one at a time (the soak run reads them from a pipe as
// ricebatch writes them, so that a million frames need no disk).
class ObjectLineChecker {
 public:
  void add(const std::string& line);
  // Call at end of input: a last line without its '\n' is a problem.
  void finish(const std::string& unterminated_rest);
  const ReportCheck& result() const { return check_; }

 private:
  ReportCheck check_;    // frames: frames with objects; objects: object lines that parsed
  uint64_t in_frame_ = 0;  // object lines of the frame last_frame so far
};

}  // namespace rice_soak
