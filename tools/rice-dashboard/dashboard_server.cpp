#include "dashboard_server.h"

#include <algorithm>
#include <stdexcept>

#include "dashboard_json.h"

namespace rice_dashboard {

namespace {

constexpr guint kKeepAliveSeconds = 15;
constexpr const char* kResourceRoot = "/org/rice/dashboard/";

// Every response: no script, style, image or connection from anywhere but
// this server, no inline script, no framing.
void add_safety_headers(SoupServerMessage* message) {
  SoupMessageHeaders* headers = soup_server_message_get_response_headers(message);
  soup_message_headers_replace(headers, "Content-Security-Policy",
                               "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; "
                               "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'");
  soup_message_headers_replace(headers, "X-Content-Type-Options", "nosniff");
  soup_message_headers_replace(headers, "Referrer-Policy", "no-referrer");
}

void respond(SoupServerMessage* message, guint status, const char* content_type, const char* cache_control,
             const void* data, size_t size) {
  add_safety_headers(message);
  soup_message_headers_replace(soup_server_message_get_response_headers(message), "Cache-Control", cache_control);
  soup_server_message_set_status(message, status, nullptr);
  soup_server_message_set_response(message, content_type, SOUP_MEMORY_COPY, static_cast<const char*>(data), size);
}

void respond_text(SoupServerMessage* message, guint status, const std::string& text) {
  respond(message, status, "text/plain; charset=utf-8", "no-store", text.data(), text.size());
}

constexpr const char* kImagePrefix = "/lines/";
constexpr const char* kImageSuffix = "/image.jpg";

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

DashboardServer::DashboardServer(const LineBook& book, const ListenAddress& listen,
                                 std::function<std::string()> snapshot)
    : book_(book), snapshot_(std::move(snapshot)) {
  server_ = soup_server_new("server-header", "rice-dashboard", nullptr);
  soup_server_add_handler(server_, nullptr, handle, this, nullptr);

  GInetAddress* ip = g_inet_address_new_from_string(listen.host.c_str());
  if (!ip) {
    g_object_unref(server_);
    throw std::runtime_error("listen address '" + listen.host + "' is not an IP address (write 127.0.0.1, not a name)");
  }
  GSocketAddress* address = g_inet_socket_address_new(ip, static_cast<guint16>(listen.port));
  g_object_unref(ip);
  GError* error = nullptr;
  const gboolean listening = soup_server_listen(server_, address, static_cast<SoupServerListenOptions>(0), &error);
  g_object_unref(address);
  if (!listening) {
    std::string why = "cannot listen on " + listen.host + ":" + std::to_string(listen.port) + ": " + error->message;
    g_error_free(error);
    g_object_unref(server_);
    throw std::runtime_error(why);
  }
  GSList* uris = soup_server_get_uris(server_);
  if (uris) {
    char* text = g_uri_to_string(static_cast<GUri*>(uris->data));
    url_ = text;
    g_free(text);
  }
  g_slist_free_full(uris, reinterpret_cast<GDestroyNotify>(g_uri_unref));
  keep_alive_source_ = g_timeout_add_seconds(kKeepAliveSeconds, keep_alive, this);
}

DashboardServer::~DashboardServer() {
  if (keep_alive_source_) g_source_remove(keep_alive_source_);
  for (SoupServerMessage* client : clients_) {
    g_signal_handlers_disconnect_by_data(client, this);
    g_object_unref(client);
  }
  soup_server_disconnect(server_);
  g_object_unref(server_);
}

std::string DashboardServer::url() const { return url_; }

void DashboardServer::handle(SoupServer*, SoupServerMessage* message, const char* path_text, GHashTable*,
                             gpointer data) {
  auto* self = static_cast<DashboardServer*>(data);
  const char* method = soup_server_message_get_method(message);
  const bool head = method == SOUP_METHOD_HEAD;
  if (method != SOUP_METHOD_GET && !head) {
    soup_message_headers_replace(soup_server_message_get_response_headers(message), "Allow", "GET, HEAD");
    respond_text(message, SOUP_STATUS_METHOD_NOT_ALLOWED, "rice-dashboard is read-only: GET and HEAD only\n");
    return;
  }
  const std::string path = path_text ? path_text : "";
  if (path == "/")
    self->serve_resource(message, "index.html", "text/html; charset=utf-8");
  else if (path == "/app.js")
    self->serve_resource(message, "app.js", "text/javascript; charset=utf-8");
  else if (path == "/style.css")
    self->serve_resource(message, "style.css", "text/css; charset=utf-8");
  else if (path == "/api/lines")
    self->serve_api_lines(message);
  else if (path == "/events")
    self->serve_events(message, head);
  else if (path.rfind(kImagePrefix, 0) == 0 && ends_with(path, kImageSuffix))
    self->serve_image(message, path);
  else
    respond_text(message, SOUP_STATUS_NOT_FOUND, "not found\n");
}

void DashboardServer::serve_resource(SoupServerMessage* message, const char* resource, const char* content_type) {
  const std::string name = std::string(kResourceRoot) + resource;
  GBytes* bytes = g_resources_lookup_data(name.c_str(), G_RESOURCE_LOOKUP_FLAGS_NONE, nullptr);
  if (!bytes) {
    respond_text(message, SOUP_STATUS_INTERNAL_SERVER_ERROR, "resource missing from the program\n");
    return;
  }
  gsize size = 0;
  const void* data = g_bytes_get_data(bytes, &size);
  respond(message, SOUP_STATUS_OK, content_type, "no-cache", data, size);
  g_bytes_unref(bytes);
}

void DashboardServer::serve_api_lines(SoupServerMessage* message) {
  const std::string json = api_lines_json(book_);
  respond(message, SOUP_STATUS_OK, "application/json", "no-store", json.data(), json.size());
}

void DashboardServer::serve_image(SoupServerMessage* message, const std::string& path) {
  const size_t prefix = std::char_traits<char>::length(kImagePrefix);
  const size_t suffix = std::char_traits<char>::length(kImageSuffix);
  const std::string escaped = path.substr(prefix, path.size() - prefix - suffix);
  // The line name, percent-decoded; a name cannot hold '/' (an MQTT topic level).
  char* name = g_uri_unescape_string(escaped.c_str(), "/");
  const LineState* line = name ? book_.find(name) : nullptr;
  g_free(name);
  if (!line || line->image_jpeg.empty()) {
    respond_text(message, SOUP_STATUS_NOT_FOUND, "no snapshot for this line\n");
    return;
  }
  respond(message, SOUP_STATUS_OK, "image/jpeg", "no-store", line->image_jpeg.data(), line->image_jpeg.size());
}

void DashboardServer::serve_events(SoupServerMessage* message, bool head) {
  if (clients_.size() >= kMaxClients) {
    respond_text(message, SOUP_STATUS_SERVICE_UNAVAILABLE, "too many pages open on this dashboard\n");
    return;
  }
  add_safety_headers(message);
  SoupMessageHeaders* headers = soup_server_message_get_response_headers(message);
  soup_message_headers_replace(headers, "Cache-Control", "no-store");
  soup_message_headers_set_content_type(headers, "text/event-stream", nullptr);
  soup_server_message_set_status(message, SOUP_STATUS_OK, nullptr);
  if (head) return;
  soup_message_headers_set_encoding(headers, SOUP_ENCODING_CHUNKED);
  // Chunks already written are freed: a page open for days costs nothing.
  soup_message_body_set_accumulate(soup_server_message_get_response_body(message), FALSE);
  g_object_ref(message);
  clients_.push_back(message);
  g_signal_connect(message, "finished", G_CALLBACK(client_finished), this);
  send(message, snapshot_());
}

void DashboardServer::send(SoupServerMessage* message, const std::string& text) {
  soup_message_body_append(soup_server_message_get_response_body(message), SOUP_MEMORY_COPY, text.data(), text.size());
  soup_server_message_unpause(message);
}

void DashboardServer::broadcast(const std::string& event_text) {
  for (SoupServerMessage* client : clients_) send(client, event_text);
}

void DashboardServer::client_finished(SoupServerMessage* message, gpointer data) {
  auto* self = static_cast<DashboardServer*>(data);
  auto it = std::find(self->clients_.begin(), self->clients_.end(), message);
  if (it == self->clients_.end()) return;
  self->clients_.erase(it);
  g_signal_handlers_disconnect_by_data(message, self);
  g_object_unref(message);
}

gboolean DashboardServer::keep_alive(gpointer data) {
  // A comment line: keeps proxies from closing the stream and lets libsoup
  // notice pages that went away.
  static_cast<DashboardServer*>(data)->broadcast(": keep-alive\n\n");
  return G_SOURCE_CONTINUE;
}

}  // namespace rice_dashboard
