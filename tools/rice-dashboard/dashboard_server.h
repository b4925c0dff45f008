// The dashboard's HTTP side (libsoup 3): a fixed table of routes, read-only
// (GET and HEAD), no file system access from requests.
//
//   /            the page            /api/lines            JSON of every line
//   /app.js      its script          /events               server-sent events
//   /style.css   its style           /lines/<name>/image.jpg  last snapshot
//
// The page, script and style are compiled into the program (GResource).
#pragma once

#include <libsoup/soup.h>

#include <functional>
#include <string>
#include <vector>

#include "line_state.h"
#include "listen_address.h"

namespace rice_dashboard {

class DashboardServer {
 public:
  // snapshot() gives the event stream's first message (the whole state).
  // Throws std::runtime_error when the address cannot be bound.
  DashboardServer(const LineBook& book, const ListenAddress& listen, std::function<std::string()> snapshot);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  // Sends one event (sse_event's text) to every connected page.
  void broadcast(const std::string& event_text);
  size_t clients() const { return clients_.size(); }
  std::string url() const;  // http://host:port/ as bound

  static constexpr size_t kMaxClients = 32;

 private:
  static void handle(SoupServer*, SoupServerMessage* message, const char* path, GHashTable*, gpointer self);
  static void client_finished(SoupServerMessage* message, gpointer self);
  static gboolean keep_alive(gpointer self);
  void serve_resource(SoupServerMessage* message, const char* resource, const char* content_type);
  void serve_api_lines(SoupServerMessage* message);
  void serve_events(SoupServerMessage* message, bool head);
  void serve_image(SoupServerMessage* message, const std::string& path);
  void send(SoupServerMessage* message, const std::string& text);

  const LineBook& book_;
  std::function<std::string()> snapshot_;
  SoupServer* server_ = nullptr;
  std::vector<SoupServerMessage*> clients_;
  guint keep_alive_source_ = 0;
  std::string url_;
};

}  // namespace rice_dashboard
