#include "dashboard_json.h"

#include "io/json_writer.h"

namespace rice_dashboard {

namespace {

rice::JsonLineWriter line_fields(const LineState& line) {
  rice::JsonLineWriter writer;
  writer.field("name", line.name)
      .field("status", line.status)
      .field("batches", static_cast<uint64_t>(line.batches))
      .field("duplicates", static_cast<uint64_t>(line.duplicates))
      .field("rejected", static_cast<uint64_t>(line.rejected))
      .field("last_rejection", line.last_rejection.empty() ? nullptr : line.last_rejection.c_str())
      .field("last_message_ms", static_cast<int64_t>(line.last_message_ms))
      .field("image_version", static_cast<uint64_t>(line.image_version));
  if (line.latest_batch_json.empty())
    writer.null_field("latest_batch");
  else
    writer.raw_field("latest_batch", line.latest_batch_json);
  if (line.health_json.empty())
    writer.null_field("health");
  else
    writer.raw_field("health", line.health_json);
  return writer;
}

}  // namespace

std::string trend_point_json(const TrendPoint& p) {
  return rice::json_array({static_cast<double>(p.received_ms), static_cast<double>(p.batch), p.count_pct, p.count_low,
                           p.count_high, p.mass_pct, p.mass_low, p.mass_high},
                          15);
}

std::string line_json(const LineState& line, bool with_trend) {
  rice::JsonLineWriter writer = line_fields(line);
  if (with_trend) {
    std::string trend = "[";
    for (const TrendPoint& point : line.trend) {
      if (trend.size() > 1) trend += ',';
      trend += trend_point_json(point);
    }
    writer.raw_field("trend", trend + "]");
  }
  return writer.str();
}

std::string api_lines_json(const LineBook& book) {
  std::string lines = "[";
  for (const auto& [name, line] : book.lines()) {
    if (lines.size() > 1) lines += ',';
    lines += line_json(line, false);
  }
  return rice::JsonLineWriter().raw_field("lines", lines + "]").str();
}

std::string broker_json(const BrokerState& broker) {
  return rice::JsonLineWriter()
      .field("url", broker.url)
      .field("connected", broker.connected)
      .field("message", broker.message)
      .str();
}

std::string snapshot_json(const LineBook& book, const BrokerState& broker, int64_t now_ms) {
  std::string lines = "[";
  for (const auto& [name, line] : book.lines()) {
    if (lines.size() > 1) lines += ',';
    lines += line_json(line, true);
  }
  return rice::JsonLineWriter()
      .field("now_ms", now_ms)
      .field("history_hours", book.limits().history_hours)
      .raw_field("broker", broker_json(broker))
      .raw_field("lines", lines + "]")
      .str();
}

std::string line_event_json(const LineState& line, const TrendPoint* added_point) {
  rice::JsonLineWriter writer = line_fields(line);
  if (added_point) writer.raw_field("point", trend_point_json(*added_point));
  return writer.str();
}

std::string sse_event(const std::string& name, const std::string& data) {
  // A carriage return ends a line in an event stream as a line feed does.
  std::string event = "event: " + name + "\ndata: ";
  for (char c : data) event += (c == '\n' || c == '\r') ? std::string("\ndata: ") : std::string(1, c);
  return event + "\n\n";
}

}  // namespace rice_dashboard
