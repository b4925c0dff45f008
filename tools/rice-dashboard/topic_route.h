// Which line and which kind of message an MQTT topic carries, under the
// layout ricepublish writes: <prefix>/<line>/batch|status|health|image.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rice_dashboard {

enum class TopicKind { batch, status, health, image };

struct TopicRoute {
  std::string line;
  TopicKind kind = TopicKind::batch;
};

// Throws std::invalid_argument when prefix is empty, starts or ends with '/',
// or holds the wildcards '+' or '#'.
void check_topic_prefix(const std::string& prefix);

// The four subscription filters: <prefix>/+/batch, …/status, …/health, …/image.
std::vector<std::string> subscription_filters(const std::string& prefix);

// The line and kind of topic, or nothing when it is not <prefix>/<line>/<kind>
// with a non-empty line and one of the four kinds.
std::optional<TopicRoute> route_topic(const std::string& prefix, const std::string& topic);

const char* to_string(TopicKind kind);

}  // namespace rice_dashboard
