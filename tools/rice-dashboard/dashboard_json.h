// The JSON the dashboard serves: /api/lines, the page's first snapshot and
// its per-change events, and the server-sent-events framing. Every string
// from the broker goes out JSON-escaped; the page shows it with textContent.
#pragma once

#include <cstdint>
#include <string>

#include "line_state.h"

namespace rice_dashboard {

// {"name", "status", "batches", "duplicates", "rejected", "last_rejection",
//  "last_message_ms", "image_version", "latest_batch": {…}|null,
//  "health": {…}|null} and, with with_trend, "trend": [[…], …] where each
// point is [received_ms, batch, count %, low, high, mass %, low, high].
std::string line_json(const LineState& line, bool with_trend);

// One trend point as the array above (NaN as null).
std::string trend_point_json(const TrendPoint& point);

// /api/lines: {"lines": [line_json without trend, …]} in name order.
std::string api_lines_json(const LineBook& book);

// The dashboard's own link to the broker, shown on the page.
struct BrokerState {
  std::string url;
  bool connected = false;
  std::string message;  // "connected to …", "… refused the connection: …"
};

// {"url", "connected", "message"}
std::string broker_json(const BrokerState& broker);

// The page's first message: {"now_ms", "history_hours", "broker": {…},
// "lines": [with trend]}.
std::string snapshot_json(const LineBook& book, const BrokerState& broker, int64_t now_ms);

// A change on one line: line_json without trend, plus "point" when a batch
// was added.
std::string line_event_json(const LineState& line, const TrendPoint* added_point);

// "event: <name>\ndata: <line>\n…\n\n"; every line of data (ended by LF or CR) gets its own
// "data:" prefix, so no payload can end the event early.
std::string sse_event(const std::string& name, const std::string& data);

}  // namespace rice_dashboard
