// What the dashboard knows about each production line it has heard on the
// broker: its status, last health object, last snapshot, and the batches of
// the last hours. Batch and health messages are deduplicated by (stream_id,
// batch): ricepublish sends its recent lines again after every reconnection
// (resend-seconds), so replays are the rule, and a line this dashboard missed
// may come after newer ones; such a late line joins the trend but never
// replaces the latest batch or health shown. Framework-free: the MQTT and
// HTTP sides only feed it and read it.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace rice_dashboard {

// The figures of one batch the trend chart draws. NaN when the batch line
// did not carry them (a batch with no singles, a line without mass model).
struct TrendPoint {
  int64_t received_ms = 0;  // wall clock when the dashboard received it
  int64_t batch = 0;
  double count_pct = 0, count_low = 0, count_high = 0;
  double mass_pct = 0, mass_low = 0, mass_high = 0;
};

// One batch line as decoded from the broker (batch_message.h).
struct BatchMessage {
  std::string stream_id;  // empty when the line carried none: no deduplication
  int64_t batch = 0;
  std::string json;  // the whole batch line, re-encoded as one line of JSON
  TrendPoint point;  // received_ms is set by LineBook
};

// One health object as decoded from the broker (batch_message.h).
struct HealthMessage {
  std::string stream_id;  // empty when the object carried none: no deduplication
  int64_t batch = -1;     // -1 when it carried none
  std::string json;       // the object, re-encoded as one line of JSON
};

// Keys already received, oldest first, at most `limit` remembered.
template <typename Key>
struct RecentKeys {
  std::set<Key> keys;
  std::deque<Key> order;
  // False when key was there already.
  bool insert(const Key& key, size_t limit) {
    if (!keys.insert(key).second) return false;
    order.push_back(key);
    while (order.size() > limit) {
      keys.erase(order.front());
      order.pop_front();
    }
    return true;
  }
  bool contains(const Key& key) const { return keys.count(key) > 0; }
};

// Which message of a stream is the newest shown: a stream, once a newer one
// replaced it (a pipeline restart), never comes back as the newest.
struct ShownIdentity {
  std::string stream_id;
  int64_t batch = -1;
};

struct LineState {
  std::string name;
  std::string status = "unknown";  // the retained status text: online, offline
  std::string health_json;         // the last health object; empty = none yet
  std::string latest_batch_json;   // the last new batch line; empty = none yet
  std::deque<TrendPoint> trend;    // oldest first, within the history window
  std::string image_jpeg;          // the last snapshot; empty = none yet
  uint64_t image_version = 0;      // counts snapshots, for the page's cache
  uint64_t batches = 0;            // new batch lines received
  uint64_t duplicates = 0;         // batch lines dropped as already seen
  uint64_t rejected = 0;           // messages refused as malformed
  std::string last_rejection;      // why the last one was refused
  int64_t last_message_ms = 0;     // wall clock of the last message of any kind

  // Keys (stream_id, batch) already received, oldest first, bounded.
  RecentKeys<std::pair<std::string, int64_t>> seen_batches, seen_health;
  ShownIdentity latest_batch_identity, health_identity;
  RecentKeys<std::string> replaced_streams;  // streams a newer stream took over from
};

struct LineBookLimits {
  double history_hours = 8.0;  // trend points older than this are dropped
  size_t max_points = 20000;   // per line, whatever their age
  size_t max_lines = 64;       // lines beyond this are refused (a rogue publisher)
  size_t dedup_keys = 100000;  // (stream_id, batch) keys remembered per line, for batches and for health
};

class LineBook {
 public:
  enum class Outcome { added, duplicate, refused_line };

  explicit LineBook(LineBookLimits limits = {}) : limits_(limits) {}

  // A batch line: kept unless (stream_id, batch) was seen before on this line;
  // the latest batch unless older than the one shown (same stream, lower
  // batch, or a stream a newer one replaced).
  Outcome add_batch(const std::string& line, BatchMessage message, int64_t now_ms);
  Outcome set_status(const std::string& line, const std::string& status, int64_t now_ms);
  // Shown unless (stream_id, batch) was seen before or it is older than the one shown.
  Outcome set_health(const std::string& line, HealthMessage health, int64_t now_ms);
  Outcome set_image(const std::string& line, std::string jpeg, int64_t now_ms);
  // A message for line that could not be decoded: counted, reason kept.
  Outcome reject(const std::string& line, const std::string& reason, int64_t now_ms);

  // Drops trend points older than the history window. Returns how many.
  size_t expire(int64_t now_ms);

  const LineState* find(const std::string& line) const;
  const std::map<std::string, LineState>& lines() const { return lines_; }
  const LineBookLimits& limits() const { return limits_; }

 private:
  LineState* line_for(const std::string& line, int64_t now_ms);
  // Whether (stream_id, batch) is at least as new as `shown`; takes it as shown when it is.
  bool take_if_newer(LineState& state, ShownIdentity& shown, const std::string& stream_id, int64_t batch);
  int64_t history_ms() const { return static_cast<int64_t>(limits_.history_hours * 3600.0 * 1000.0); }

  LineBookLimits limits_;
  std::map<std::string, LineState> lines_;
};

}  // namespace rice_dashboard
