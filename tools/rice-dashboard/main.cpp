// rice-dashboard: a live page for every production line publishing to an
// MQTT broker (ricepublish's topics), served by libsoup 3 on 127.0.0.1.
#include <glib-unix.h>
#include <glib.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "broker_message.h"
#include "common/cli.h"
#include "dashboard_json.h"
#include "dashboard_server.h"
#include "io/broker_address.h"
#include "io/credentials_file.h"
#include "line_state.h"
#include "listen_address.h"
#include "mqtt_subscriber.h"
#include "topic_route.h"

using namespace rice_dashboard;

namespace {

int64_t wall_clock_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

constexpr guint kExpireSeconds = 60;

struct Dashboard {
  std::string prefix;
  LineBook book;
  BrokerState broker;
  std::unique_ptr<DashboardServer> server;

  void changed(const std::string& line, const TrendPoint* point) {
    if (const LineState* state = book.find(line)) server->broadcast(sse_event("line", line_event_json(*state, point)));
  }

  void on_message(const std::string& topic, const std::string& payload) {
    const std::optional<TopicRoute> route = route_topic(prefix, topic);
    if (!route) return;
    const std::string& line = route->line;
    if (!g_utf8_validate(line.data(), static_cast<gssize>(line.size()), nullptr)) return;
    const int64_t now = wall_clock_ms();
    LineBook::Outcome outcome = LineBook::Outcome::added;
    const TrendPoint* point = nullptr;
    try {
      switch (route->kind) {
        case TopicKind::batch:
          outcome = book.add_batch(line, decode_batch(payload), now);
          if (outcome == LineBook::Outcome::added) point = &book.find(line)->trend.back();
          break;
        case TopicKind::status:
          outcome = book.set_status(line, decode_status(payload), now);
          break;
        case TopicKind::health:
          outcome = book.set_health(line, decode_health(payload), now);
          break;
        case TopicKind::image:
          check_jpeg(payload);
          outcome = book.set_image(line, payload, now);
          break;
      }
    } catch (const std::invalid_argument& error) {
      std::fprintf(stderr, "rice-dashboard: refused a message on %s: %s\n", topic.c_str(), error.what());
      outcome = book.reject(line, std::string(to_string(route->kind)) + ": " + error.what(), now);
    }
    if (outcome == LineBook::Outcome::refused_line) {
      std::fprintf(stderr, "rice-dashboard: ignored %s: already showing %zu lines (--max-lines)\n", topic.c_str(),
                   book.limits().max_lines);
      return;
    }
    changed(line, point);
  }

  void on_connection(bool connected, const std::string& message) {
    broker.connected = connected;
    broker.message = message;
    std::fprintf(stderr, "rice-dashboard: broker %s\n", message.c_str());
    if (server) server->broadcast(sse_event("broker", broker_json(broker)));
  }
};

gboolean quit_loop(gpointer loop) {
  g_main_loop_quit(static_cast<GMainLoop*>(loop));
  return G_SOURCE_REMOVE;
}

}  // namespace

int main(int argc, char** argv) {
  std::string broker_text = "mqtt://127.0.0.1:1883";
  std::string prefix = "rice";
  std::string listen_text = "127.0.0.1:8080";
  std::string credentials_file, ca_file;
  double history_hours = LineBookLimits{}.history_hours;
  long long max_lines = static_cast<long long>(LineBookLimits{}.max_lines);

  rice_cli::Options cli("rice-dashboard [OPTION...]",
                        "Serves a live page of every production line publishing to an MQTT broker under\n"
                        "<prefix>/<line>/batch|status|health|image (ricepublish's topics): broken % by count\n"
                        "and by mass with their 95 % intervals, their trend, the length histogram, health,\n"
                        "warnings, online/offline and the last snapshot, updated by server-sent events.\n"
                        "Also GET /api/lines (JSON). Read-only; listens on loopback unless told otherwise.");
  cli.text("broker", "URL", &broker_text, "the broker, mqtt://host:port or mqtts://host:port (TLS)")
      .text("topic-prefix", "PREFIX", &prefix, "first topic levels, before the line name")
      .text("listen", "IP:PORT", &listen_text, "where the page is served; 0.0.0.0:8080 opens it to the network")
      .text("credentials-file", "FILE", &credentials_file,
            "user=/password= lines for the broker (not on the command line)")
      .text("ca-file", "FILE", &ca_file, "CA certificate (PEM) to trust for mqtts:// (default: the system's)")
      .real("history-hours", "H", &history_hours, "hours of batches kept for the trend")
      .integer("max-lines", "N", &max_lines, "most lines shown; more are ignored with a message");
  bool stop = false;
  if (int rc = cli.parse(argc, argv, 1, nullptr, &stop); rc || stop) return rc;

  SubscriberConfig config;
  ListenAddress listen;
  try {
    config.broker = rice::parse_broker_address(broker_text);
    check_topic_prefix(prefix);
    listen = parse_listen_address(listen_text);
    if (!(history_hours > 0 && history_hours <= 24 * 366))
      throw std::invalid_argument("--history-hours must be above 0 and at most a year (8784)");
    if (max_lines < 1) throw std::invalid_argument("--max-lines must be at least 1");
    if (!credentials_file.empty()) {
      const rice::Credentials credentials = rice::read_credentials_file(credentials_file);
      if (credentials.readable_by_others)
        std::fprintf(stderr, "rice-dashboard: warning: %s can be read by other users (chmod 600 it)\n",
                     credentials_file.c_str());
      config.user = credentials.user;
      config.password = credentials.password;
    }
    if (!ca_file.empty() && !config.broker.tls)
      throw std::invalid_argument("--ca-file is for TLS: use an mqtts:// broker address");
  } catch (const std::exception& error) {
    return cli.error(error.what());
  }
  config.ca_file = ca_file;
  config.topic_prefix = prefix;

  LineBookLimits limits;
  limits.history_hours = history_hours;
  limits.max_lines = static_cast<size_t>(max_lines);
  Dashboard dashboard{prefix, LineBook(limits), BrokerState{rice::to_string(config.broker), false, "connecting"},
                      nullptr};

  GMainLoop* loop = g_main_loop_new(nullptr, FALSE);
  std::unique_ptr<MqttSubscriber> subscriber;
  try {
    dashboard.server = std::make_unique<DashboardServer>(dashboard.book, listen, [&dashboard] {
      return sse_event("snapshot", snapshot_json(dashboard.book, dashboard.broker, wall_clock_ms()));
    });
    subscriber = std::make_unique<MqttSubscriber>(
        config, g_main_loop_get_context(loop),
        [&dashboard](const std::string& topic, const std::string& payload) { dashboard.on_message(topic, payload); },
        [&dashboard](bool connected, const std::string& message) { dashboard.on_connection(connected, message); });
    subscriber->start();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rice-dashboard: %s\n", error.what());
    g_main_loop_unref(loop);
    return 1;
  }
  std::printf("rice-dashboard: serving %s (lines from %s under %s/)\n", dashboard.server->url().c_str(),
              dashboard.broker.url.c_str(), prefix.c_str());
  std::fflush(stdout);

  g_timeout_add_seconds(
      kExpireSeconds,
      [](gpointer data) -> gboolean {
        static_cast<Dashboard*>(data)->book.expire(wall_clock_ms());
        return G_SOURCE_CONTINUE;
      },
      &dashboard);
  g_unix_signal_add(SIGINT, quit_loop, loop);
  g_unix_signal_add(SIGTERM, quit_loop, loop);
  g_main_loop_run(loop);

  subscriber.reset();
  dashboard.server.reset();
  g_main_loop_unref(loop);
  return 0;
}
