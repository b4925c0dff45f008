// rice-dashboard against a test broker without a browser: TLS with a test CA
// and a password from a credentials file, a wrong password reported rather
// than hung on, and malformed messages refused, counted and survived.
#include <gtest/gtest.h>
#include <json-glib/json-glib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "dashboard_test_support.h"
#include "mqtt_test_broker.h"
#include "test_ca.h"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using rice_test::ChildProcess;

struct Folder {
  std::string path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("rice-dashboard-" + name + "-" + std::to_string(getpid()))) {
    fs::create_directories(path);
  }
  ~Folder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

std::string write_credentials(const std::string& folder, const std::string& user, const std::string& password) {
  const std::string file = folder + "/credentials";
  std::ofstream(file) << "# the dashboard's broker account\nuser=" << user << "\npassword=" << password << "\n";
  chmod(file.c_str(), 0600);
  return file;
}

// Starts rice-dashboard with args after --listen on a free port; waits
// until it serves. Returns the page's base URL.
std::string start_dashboard(ChildProcess& child, std::vector<std::string> args, const std::string& log) {
  const char* exe = std::getenv("RICE_DASHBOARD");
  if (!exe) throw std::runtime_error("RICE_DASHBOARD must name the rice-dashboard executable");
  const int port = rice_test::free_loopback_port();
  args.insert(args.begin(), {exe, "--listen", "127.0.0.1:" + std::to_string(port)});
  child.pid = rice_test::spawn_process(args, log);
  for (int i = 0; i < 100 && !rice_test::loopback_port_accepts(port); ++i) std::this_thread::sleep_for(100ms);
  if (!rice_test::loopback_port_accepts(port))
    throw std::runtime_error("rice-dashboard does not serve: " + rice_test::read_text_file(log));
  return "http://127.0.0.1:" + std::to_string(port);
}

// mosquitto_pub with args; true when it exited 0.
bool publish(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> command = {"mosquitto_pub", "-h", "127.0.0.1", "-q", "1"};
  command.insert(command.end(), args.begin(), args.end());
  return rice_test::wait_process(rice_test::spawn_process(command, log), 20s) == 0;
}

// /api/lines's entry for line as JSON text, polled until want(entry) or 20 s.
template <typename Want>
bool wait_for_line(const std::string& base, const std::string& line, Want want) {
  for (int i = 0; i < 100; ++i) {
    const rice_test::HttpResponse api = rice_test::http_get(base + "/api/lines");
    JsonParser* parser = json_parser_new();
    bool done = false;
    if (api.status == 200 && json_parser_load_from_data(parser, api.body.c_str(), -1, nullptr)) {
      JsonArray* lines = json_object_get_array_member(json_node_get_object(json_parser_get_root(parser)), "lines");
      for (guint k = 0; k < json_array_get_length(lines); ++k) {
        JsonObject* entry = json_array_get_object_element(lines, k);
        if (line == json_object_get_string_member(entry, "name") && want(entry)) done = true;
      }
    }
    g_object_unref(parser);
    if (done) return true;
    std::this_thread::sleep_for(200ms);
  }
  return false;
}

}  // namespace

TEST(DashboardBroker, ReadsALineOverTlsWithAPasswordFromAFile) {
  Folder folder("tls");
  const rice_test::TestCa ca = rice_test::make_test_ca(folder.path);
  rice_test::BrokerOptions options;
  options.user = "dashboard";
  options.password = "pa ss=word";
  options.ca_file = ca.ca_file;
  options.cert_file = ca.cert_file;
  options.key_file = ca.key_file;
  rice_test::MqttTestBroker broker(options);
  ASSERT_EQ(broker.url().rfind("mqtts://", 0), 0u);

  ChildProcess dashboard;
  const std::string log = folder.path + "/dashboard.log";
  const std::string base = start_dashboard(dashboard,
                                           {"--broker", broker.url(), "--ca-file", ca.ca_file, "--credentials-file",
                                            write_credentials(folder.path, options.user, options.password)},
                                           log);
  const std::vector<std::string> tls = {
      "-p", std::to_string(broker.port()), "--cafile", ca.ca_file, "-u", options.user, "-P", options.password};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.begin(), tls.begin(), tls.end());
    return args;
  };
  ASSERT_TRUE(publish(with({"-t", "rice/tls-line/status", "-r", "-m", "online"}), folder.path + "/pub.log"))
      << rice_test::read_text_file(folder.path + "/pub.log");
  ASSERT_TRUE(publish(with({"-t", "rice/tls-line/batch", "-m",
                            "{\"stream_id\":\"s\",\"line\":\"tls-line\",\"batch\":3,\"broken_pct_count\":12.5}"}),
                      folder.path + "/pub.log"));
  EXPECT_TRUE(wait_for_line(base, "tls-line", [](JsonObject* entry) {
    JsonNode* batch = json_object_get_member(entry, "latest_batch");
    return std::string(json_object_get_string_member(entry, "status")) == "online" && batch &&
           JSON_NODE_HOLDS_OBJECT(batch) && json_object_get_int_member(json_node_get_object(batch), "batch") == 3 &&
           json_object_get_double_member(json_node_get_object(batch), "broken_pct_count") == 12.5;
  })) << rice_test::read_text_file(log);
  // The password is in no log of ours.
  EXPECT_EQ(rice_test::read_text_file(log).find(options.password), std::string::npos);
}

TEST(DashboardBroker, AWrongPasswordIsReportedAndTheServerStaysUp) {
  Folder folder("password");
  rice_test::BrokerOptions options;
  options.user = "dashboard";
  options.password = "right";
  rice_test::MqttTestBroker broker(options);
  ChildProcess dashboard;
  const std::string log = folder.path + "/dashboard.log";
  const std::string base = start_dashboard(
      dashboard, {"--broker", broker.url(), "--credentials-file", write_credentials(folder.path, "dashboard", "wrong")},
      log);
  bool reported = false;
  for (int i = 0; i < 100 && !reported; ++i) {
    reported = rice_test::read_text_file(log).find("refused the connection") != std::string::npos;
    if (!reported) std::this_thread::sleep_for(100ms);
  }
  EXPECT_TRUE(reported) << rice_test::read_text_file(log);
  EXPECT_NE(rice_test::read_text_file(log).find(broker.url()), std::string::npos);  // names the broker
  EXPECT_EQ(rice_test::read_text_file(log).find("wrong"), std::string::npos);       // never the password
  EXPECT_TRUE(dashboard.running());
  const rice_test::HttpResponse api = rice_test::http_get(base + "/api/lines");
  EXPECT_EQ(api.status, 200u);
  EXPECT_EQ(api.body, "{\"lines\":[]}");
}

TEST(DashboardBroker, RefusesMalformedMessagesCountsThemAndGoesOn) {
  Folder folder("malformed");
  rice_test::MqttTestBroker broker;
  ChildProcess dashboard;
  const std::string log = folder.path + "/dashboard.log";
  const std::string base = start_dashboard(dashboard, {"--broker", broker.url()}, log);
  const std::string pub_log = folder.path + "/pub.log";
  const std::string port = std::to_string(broker.port());
  ASSERT_TRUE(publish({"-p", port, "-t", "rice/bad/batch", "-m", "{\"batch\":1} {\"batch\":2}"}, pub_log));
  ASSERT_TRUE(publish({"-p", port, "-t", "rice/bad/image", "-m", "<html>not a jpeg</html>"}, pub_log));
  ASSERT_TRUE(publish({"-p", port, "-t", "rice/bad/health", "-m", "[1,2]"}, pub_log));
  ASSERT_TRUE(publish({"-p", port, "-t", "rice/bad/batch", "-m", "{\"batch\":0,\"stream_id\":\"s\"}"}, pub_log));
  EXPECT_TRUE(wait_for_line(base, "bad", [](JsonObject* entry) {
    return json_object_get_int_member(entry, "rejected") == 3 && json_object_get_int_member(entry, "batches") == 1 &&
           json_object_get_int_member(entry, "image_version") == 0;
  })) << rice_test::http_get(base + "/api/lines").body;
  const std::string text = rice_test::read_text_file(log);
  EXPECT_NE(text.find("more follows the first object"), std::string::npos) << text;
  EXPECT_NE(text.find("not a JPEG"), std::string::npos) << text;
  EXPECT_NE(text.find("health message is not a JSON object"), std::string::npos) << text;
  EXPECT_EQ(rice_test::http_get(base + "/lines/bad/image.jpg").status, 404u);
  EXPECT_TRUE(dashboard.running());
}

TEST(DashboardBroker, ServesAFixedReadOnlyTableOfRoutes) {
  Folder folder("routes");
  rice_test::MqttTestBroker broker;
  ChildProcess dashboard;
  const std::string base = start_dashboard(dashboard, {"--broker", broker.url()}, folder.path + "/dashboard.log");
  // The page and its two assets, from the program itself.
  const rice_test::HttpResponse page = rice_test::http_get(base + "/");
  EXPECT_EQ(page.status, 200u);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_NE(page.body.find("<script src=\"/app.js\""), std::string::npos);
  EXPECT_EQ(page.body.find("http"), std::string::npos);  // nothing from elsewhere: no URL at all
  // No inline script allowed, nothing from another origin.
  EXPECT_NE(page.content_security_policy.find("default-src 'none'"), std::string::npos);
  EXPECT_NE(page.content_security_policy.find("script-src 'self'"), std::string::npos);
  EXPECT_EQ(page.content_security_policy.find("unsafe-inline"), std::string::npos);
  const rice_test::HttpResponse script = rice_test::http_get(base + "/app.js");
  EXPECT_EQ(script.status, 200u);
  EXPECT_EQ(script.content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(script.body.find("innerHTML"), std::string::npos);  // text only
  EXPECT_EQ(rice_test::http_get(base + "/style.css").content_type, "text/css; charset=utf-8");
  EXPECT_EQ(rice_test::http_get(base + "/api/lines").content_type, "application/json");
  const rice_test::HttpResponse events = rice_test::http_request("HEAD", base + "/events");
  EXPECT_EQ(events.status, 200u);
  EXPECT_EQ(events.content_type, "text/event-stream");
  // Read-only: every other method refused, and says which are allowed.
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH"}) {
    const rice_test::HttpResponse refused = rice_test::http_request(method, base + "/api/lines");
    EXPECT_EQ(refused.status, 405u) << method;
    EXPECT_EQ(refused.allow, "GET, HEAD") << method;
  }
  // No path names a file: the source's own files, the build's, /etc are 404.
  for (const char* path : {"/index.html", "/assets/app.js", "/etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/app.js/",
                           "/lines/", "/lines//image.jpg", "/lines/x/../../etc/passwd/image.jpg"})
    EXPECT_EQ(rice_test::http_get(base + path).status, 404u) << path;
}
