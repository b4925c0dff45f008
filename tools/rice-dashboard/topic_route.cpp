#include "topic_route.h"

#include <stdexcept>

namespace rice_dashboard {

namespace {
constexpr TopicKind kKinds[] = {TopicKind::batch, TopicKind::status, TopicKind::health, TopicKind::image};
}

const char* to_string(TopicKind kind) {
  switch (kind) {
    case TopicKind::batch:
      return "batch";
    case TopicKind::status:
      return "status";
    case TopicKind::health:
      return "health";
    case TopicKind::image:
      return "image";
  }
  return "?";
}

void check_topic_prefix(const std::string& prefix) {
  if (prefix.empty()) throw std::invalid_argument("topic prefix is empty");
  if (prefix.front() == '/' || prefix.back() == '/')
    throw std::invalid_argument("topic prefix '" + prefix + "' starts or ends with '/'");
  if (prefix.find_first_of("+#") != std::string::npos)
    throw std::invalid_argument("topic prefix '" + prefix + "' holds an MQTT wildcard ('+' or '#')");
}

std::vector<std::string> subscription_filters(const std::string& prefix) {
  std::vector<std::string> filters;
  for (TopicKind kind : kKinds) filters.push_back(prefix + "/+/" + to_string(kind));
  return filters;
}

std::optional<TopicRoute> route_topic(const std::string& prefix, const std::string& topic) {
  if (topic.size() <= prefix.size() + 1 || topic.compare(0, prefix.size(), prefix) != 0 || topic[prefix.size()] != '/')
    return std::nullopt;
  const std::string rest = topic.substr(prefix.size() + 1);
  const size_t slash = rest.find('/');
  if (slash == std::string::npos || slash == 0) return std::nullopt;
  const std::string kind_text = rest.substr(slash + 1);
  for (TopicKind kind : kKinds)
    if (kind_text == to_string(kind)) return TopicRoute{rest.substr(0, slash), kind};
  return std::nullopt;
}

}  // namespace rice_dashboard
