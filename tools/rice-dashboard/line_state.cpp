#include "line_state.h"

namespace rice_dashboard {

LineState* LineBook::line_for(const std::string& line, int64_t now_ms) {
  auto it = lines_.find(line);
  if (it == lines_.end()) {
    if (lines_.size() >= limits_.max_lines) return nullptr;
    it = lines_.emplace(line, LineState{}).first;
    it->second.name = line;
  }
  it->second.last_message_ms = now_ms;
  return &it->second;
}

LineBook::Outcome LineBook::add_batch(const std::string& line, BatchMessage message, int64_t now_ms) {
  LineState* state = line_for(line, now_ms);
  if (!state) return Outcome::refused_line;
  if (!message.stream_id.empty() &&
      !state->seen_batches.insert({message.stream_id, message.batch}, limits_.dedup_keys)) {
    ++state->duplicates;
    return Outcome::duplicate;
  }
  message.point.received_ms = now_ms;
  message.point.batch = message.batch;
  state->trend.push_back(message.point);
  while (state->trend.size() > limits_.max_points) state->trend.pop_front();
  if (take_if_newer(*state, state->latest_batch_identity, message.stream_id, message.batch))
    state->latest_batch_json = std::move(message.json);
  ++state->batches;
  return Outcome::added;
}

bool LineBook::take_if_newer(LineState& state, ShownIdentity& shown, const std::string& stream_id, int64_t batch) {
  if (!stream_id.empty() && !shown.stream_id.empty()) {
    if (stream_id == shown.stream_id && batch < shown.batch) return false;  // a late line of the same run
    if (stream_id != shown.stream_id) {
      if (state.replaced_streams.contains(stream_id)) return false;  // a late line of an earlier run
      state.replaced_streams.insert(shown.stream_id, limits_.dedup_keys);
    }
  }
  shown.stream_id = stream_id;
  shown.batch = batch;
  return true;
}

LineBook::Outcome LineBook::set_status(const std::string& line, const std::string& status, int64_t now_ms) {
  LineState* state = line_for(line, now_ms);
  if (!state) return Outcome::refused_line;
  state->status = status.empty() ? "unknown" : status;
  return Outcome::added;
}

LineBook::Outcome LineBook::set_health(const std::string& line, HealthMessage health, int64_t now_ms) {
  LineState* state = line_for(line, now_ms);
  if (!state) return Outcome::refused_line;
  const bool identified = !health.stream_id.empty() && health.batch >= 0;
  if (identified && !state->seen_health.insert({health.stream_id, health.batch}, limits_.dedup_keys))
    return Outcome::duplicate;
  if (!identified || take_if_newer(*state, state->health_identity, health.stream_id, health.batch))
    state->health_json = std::move(health.json);
  return Outcome::added;
}

LineBook::Outcome LineBook::set_image(const std::string& line, std::string jpeg, int64_t now_ms) {
  LineState* state = line_for(line, now_ms);
  if (!state) return Outcome::refused_line;
  state->image_jpeg = std::move(jpeg);
  ++state->image_version;
  return Outcome::added;
}

LineBook::Outcome LineBook::reject(const std::string& line, const std::string& reason, int64_t now_ms) {
  LineState* state = line_for(line, now_ms);
  if (!state) return Outcome::refused_line;
  ++state->rejected;
  state->last_rejection = reason;
  return Outcome::added;
}

size_t LineBook::expire(int64_t now_ms) {
  const int64_t oldest_kept = now_ms - history_ms();
  size_t dropped = 0;
  for (auto& [name, state] : lines_) {
    while (!state.trend.empty() && state.trend.front().received_ms < oldest_kept) {
      state.trend.pop_front();
      ++dropped;
    }
  }
  return dropped;
}

const LineState* LineBook::find(const std::string& line) const {
  auto it = lines_.find(line);
  return it == lines_.end() ? nullptr : &it->second;
}

}  // namespace rice_dashboard
