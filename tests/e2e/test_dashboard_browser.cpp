// rice-dashboard in a real browser: a test broker, two simulated lines
// publishing at once (batch lines made by the real chain, its annotated
// frames as JPEG snapshots), the dashboard, and headless Chromium showing
// the page. Checks both lines and their latest broken % in the rendered
// page, a line name with markup shown literally, and a line that stops
// (its publisher killed: the broker's last will) turning offline while the
// page stays open.
#include <gtest/gtest.h>
#include <json-glib/json-glib.h>
#include <libsoup/soup.h>
#include <mosquitto.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "dashboard_test_support.h"
#include "headless_chromium.h"
#include "eval/json_line_reader.h"
#include "io/json_writer.h"
#include "mqtt_test_broker.h"

namespace {

using namespace std::chrono_literals;
using rice_test::ChildProcess;
using rice_test::http_get;
using rice_test::read_text_file;
namespace fs = std::filesystem;

// A line name no HTML page should ever turn into markup ('/' cannot be in
// an MQTT topic level, so no closing tag).
const std::string kMarkupLine = "<img src=x onerror=alert(1)> & \"l2\"";
const std::string kPlainLine = "line-1";

// One line's publisher: a libmosquitto client that publishes and waits for
// the broker's acknowledgement of every QoS 1 message.
class LinePublisher {
 public:
  explicit LinePublisher(int port) {
    client_ = mosquitto_new(nullptr, true, this);
    mosquitto_publish_callback_set(client_, [](mosquitto*, void* self, int) {
      auto* p = static_cast<LinePublisher*>(self);
      std::lock_guard<std::mutex> lock(p->mutex_);
      ++p->acknowledged_;
      p->changed_.notify_all();
    });
    if (mosquitto_connect(client_, "127.0.0.1", port, 30) != MOSQ_ERR_SUCCESS)
      throw std::runtime_error("publisher cannot connect to the test broker");
    mosquitto_loop_start(client_);
  }
  ~LinePublisher() {
    mosquitto_disconnect(client_);
    mosquitto_loop_stop(client_, true);
    mosquitto_destroy(client_);
  }
  void publish(const std::string& topic, const std::string& payload, bool retain) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++sent_;
    }
    const int rc =
        mosquitto_publish(client_, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1, retain);
    if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error("publish on " + topic + ": " + mosquitto_strerror(rc));
  }
  bool wait_acknowledged(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] { return acknowledged_ >= sent_; });
  }

 private:
  mosquitto* client_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  int sent_ = 0, acknowledged_ = 0;
};

// One simulated line's output of the real chain.
struct LineOutput {
  std::string name;
  std::vector<std::string> batch_lines;
  std::string last_jpeg;
  int last_batch = -1;
  double last_count_pct = NAN, last_mass_pct = NAN;
};

pid_t start_chain(const std::string& folder, const std::string& stem, int seed, double broken) {
  std::vector<std::string> args = {"gst-launch-1.0",
                                   "-q",
                                   "ricesimsrc",
                                   "num-buffers=60",
                                   "seed=" + std::to_string(seed),
                                   "broken-fraction=" + std::to_string(broken),
                                   "!",
                                   "ricecalib",
                                   "pixels-per-mm=12",
                                   "!",
                                   "ricesegment",
                                   "!",
                                   "ricesingles",
                                   "!",
                                   "ricelength",
                                   "!",
                                   "riceclassify",
                                   "!",
                                   "ricebatch",
                                   "batch-grains=300",
                                   "report-location=" + folder + "/" + stem + ".jsonl",
                                   "!",
                                   "riceoverlay",
                                   "!",
                                   "videoconvert",
                                   "!",
                                   "jpegenc",
                                   "!",
                                   "multifilesink",
                                   "location=" + folder + "/" + stem + "-%03d.jpg"};
  return rice_test::spawn_process(args, folder + "/" + stem + ".log");
}

LineOutput read_chain(const std::string& folder, const std::string& stem, const std::string& name) {
  LineOutput out;
  out.name = name;
  std::ifstream in(folder + "/" + stem + ".jsonl");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    // Read with the library's own JSON line reader, not the dashboard's.
    const rice::JsonObject batch = rice::parse_json_line(line);
    out.batch_lines.push_back(line);
    out.last_batch = static_cast<int>(rice::json_number(batch, "batch"));
    out.last_count_pct = rice::json_number(batch, "broken_pct_count");
    out.last_mass_pct = rice::json_number(batch, "broken_pct_mass");
  }
  out.last_jpeg = read_text_file(folder + "/" + stem + "-059.jpg");
  return out;
}

// ricepublish's batch message: the batch line plus stream_id and line.
std::string batch_message(const std::string& batch_line, const std::string& stream_id, const std::string& line) {
  return "{\"stream_id\":" + rice::json_quote(stream_id.c_str()) + ",\"line\":" + rice::json_quote(line.c_str()) + "," +
         batch_line.substr(1);
}

// What the page shows, read from its DOM: per card, the text of its parts.
const char* kReadCards =
    "JSON.stringify(Array.from(document.querySelectorAll('section.line')).map(s => ({"
    " name: s.querySelector('.line-name').textContent,"
    " status: s.querySelector('.status').textContent,"
    " count: s.querySelector('.figure.count .figure-value').textContent,"
    " mass: s.querySelector('.figure.mass .figure-value').textContent,"
    " facts: s.querySelector('.facts').textContent,"
    " snapshot: s.querySelector('img.snapshot').naturalWidth })))";

struct Card {
  std::string name, status, count, mass, facts;
  int snapshot_width = 0;
};

std::vector<Card> read_cards(rice_test::HeadlessChromium& browser) {
  // evaluate gives the JSON text of a string: parse it twice.
  JsonParser* outer = json_parser_new();
  std::vector<Card> cards;
  const std::string quoted = browser.evaluate(kReadCards);
  if (json_parser_load_from_data(outer, quoted.c_str(), -1, nullptr)) {
    const std::string inner_text = json_node_get_string(json_parser_get_root(outer));
    JsonParser* inner = json_parser_new();
    if (json_parser_load_from_data(inner, inner_text.c_str(), -1, nullptr)) {
      JsonArray* array = json_node_get_array(json_parser_get_root(inner));
      for (guint i = 0; i < json_array_get_length(array); ++i) {
        JsonObject* o = json_array_get_object_element(array, i);
        cards.push_back({json_object_get_string_member(o, "name"), json_object_get_string_member(o, "status"),
                         json_object_get_string_member(o, "count"), json_object_get_string_member(o, "mass"),
                         json_object_get_string_member(o, "facts"),
                         static_cast<int>(json_object_get_int_member(o, "snapshot"))});
      }
    }
    g_object_unref(inner);
  }
  g_object_unref(outer);
  return cards;
}

const Card* card_named(const std::vector<Card>& cards, const std::string& name) {
  for (const Card& c : cards)
    if (c.name == name) return &c;
  return nullptr;
}

// A JavaScript expression: true when the card named name shows status and
// its facts start with "batch <n> ".
std::string card_shows(const std::string& name, const std::string& status, int batch) {
  return "Array.from(document.querySelectorAll('section.line')).some(s => "
         "s.querySelector('.line-name').textContent === " +
         rice::json_quote(name.c_str()) +
         " && s.querySelector('.status').textContent === " + rice::json_quote(status.c_str()) +
         " && s.querySelector('.facts').textContent.startsWith('batch " + std::to_string(batch) + " '))";
}

}  // namespace

TEST(DashboardBrowser, ShowsTwoLinesLiveLiterallyAndTurnsAStoppedLineOffline) {
  const char* dashboard_exe = std::getenv("RICE_DASHBOARD");
  ASSERT_NE(dashboard_exe, nullptr) << "RICE_DASHBOARD must name the rice-dashboard executable";
  const char* screenshot_env = std::getenv("RICE_DASHBOARD_SCREENSHOT");
  const std::string folder = fs::temp_directory_path() / ("rice-dashboard-test-" + std::to_string(getpid()));
  fs::create_directories(folder);

  // Two simulated lines, run at once through the real chain: 10 % and 25 %
  // broken kernels asked of the simulator.
  const pid_t chain1 = start_chain(folder, "line1", 11, 0.10);
  const pid_t chain2 = start_chain(folder, "line2", 12, 0.25);
  ASSERT_EQ(rice_test::wait_process(chain1, 300s), 0) << read_text_file(folder + "/line1.log");
  ASSERT_EQ(rice_test::wait_process(chain2, 300s), 0) << read_text_file(folder + "/line2.log");
  const LineOutput line1 = read_chain(folder, "line1", kPlainLine);
  const LineOutput line2 = read_chain(folder, "line2", kMarkupLine);
  ASSERT_GE(line1.batch_lines.size(), 3u);
  ASSERT_GE(line2.batch_lines.size(), 3u);
  ASSERT_FALSE(line1.last_jpeg.empty());
  ASSERT_FALSE(line2.last_jpeg.empty());
  ASSERT_TRUE(std::isfinite(line1.last_count_pct) && std::isfinite(line2.last_count_pct));
  // The two lines must differ in what is checked, or a swap would pass.
  ASSERT_GT(std::fabs(line1.last_count_pct - line2.last_count_pct), 0.2);

  rice_test::MqttTestBroker broker;
  const int http_port = rice_test::free_loopback_port();
  ChildProcess dashboard;
  const std::string dashboard_log = folder + "/dashboard.log";
  dashboard.pid = rice_test::spawn_process(
      {dashboard_exe, "--broker", broker.url(), "--listen", "127.0.0.1:" + std::to_string(http_port)}, dashboard_log);
  for (int i = 0; i < 100 && !rice_test::loopback_port_accepts(http_port); ++i) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(rice_test::loopback_port_accepts(http_port)) << read_text_file(dashboard_log);
  const std::string base = "http://127.0.0.1:" + std::to_string(http_port);

  // The line that will stop: a client holding the broker's last will for its
  // status, killed later without a word (as a crashed pipeline would be).
  const std::string status2 = "rice/" + kMarkupLine + "/status";
  ChildProcess line2_will;
  line2_will.pid = rice_test::spawn_process(
      {"mosquitto_sub", "-h", "127.0.0.1", "-p", std::to_string(broker.port()), "-t", "rice/will-holder/nothing", "-q",
       "1", "--will-topic", status2, "--will-payload", "offline", "--will-qos", "1", "--will-retain"},
      folder + "/will.log");

  // Both lines publish at once, as ricepublish does: status, snapshot,
  // health, then one batch line every 100 ms; line 1 replays a batch at the
  // end (a spool replay after a reconnect), which the dashboard must drop.
  std::atomic<bool> publish_failed{false};
  const auto publish_line = [&](const LineOutput& line, const std::string& stream_id, bool replay) {
    try {
      LinePublisher publisher(broker.port());
      const std::string topic = "rice/" + line.name;
      publisher.publish(topic + "/status", "online", true);
      publisher.publish(topic + "/image", line.last_jpeg, true);
      publisher.publish(topic + "/health", "{\"background_level\":21.5,\"focus\":{\"edge_width_px\":1.9}}", true);
      for (const std::string& batch : line.batch_lines) {
        publisher.publish(topic + "/batch", batch_message(batch, stream_id, line.name), false);
        std::this_thread::sleep_for(100ms);
      }
      if (replay) publisher.publish(topic + "/batch", batch_message(line.batch_lines[0], stream_id, line.name), false);
      if (!publisher.wait_acknowledged(20s)) publish_failed = true;
    } catch (const std::exception&) {
      publish_failed = true;
    }
  };

  // The page is open before the lines start: what it shows comes live.
  rice_test::HeadlessChromium browser(1400, 1000);
  browser.navigate(base + "/");
  ASSERT_TRUE(browser.wait_for("document.getElementById('stream').textContent === 'page: live'", 20s)) << browser.log();

  std::thread publisher1(publish_line, line1, "line-1-stream", true);
  std::thread publisher2(publish_line, line2, "line-2-stream", false);
  publisher1.join();
  publisher2.join();
  ASSERT_FALSE(publish_failed) << broker.log();

  ASSERT_TRUE(browser.wait_for(
      card_shows(kPlainLine, "online", line1.last_batch) + " && " + card_shows(kMarkupLine, "online", line2.last_batch),
      30s))
      << browser.evaluate("document.body.innerText") << "\n"
      << read_text_file(dashboard_log);
  // The snapshots have loaded.
  ASSERT_TRUE(
      browser.wait_for("Array.from(document.querySelectorAll('img.snapshot')).every(i => i.naturalWidth > 0)", 20s));

  std::vector<Card> cards = read_cards(browser);
  ASSERT_EQ(cards.size(), 2u);
  const Card* card1 = card_named(cards, kPlainLine);
  const Card* card2 = card_named(cards, kMarkupLine);
  ASSERT_NE(card1, nullptr);
  ASSERT_NE(card2, nullptr) << "the line name with markup is not shown literally";
  // The latest broken % by count and by mass, as the chain wrote them (one decimal).
  EXPECT_NEAR(std::stod(card1->count), line1.last_count_pct, 0.051);
  EXPECT_NEAR(std::stod(card2->count), line2.last_count_pct, 0.051);
  EXPECT_NEAR(std::stod(card1->mass), line1.last_mass_pct, 0.051);
  EXPECT_NEAR(std::stod(card2->mass), line2.last_mass_pct, 0.051);
  EXPECT_GT(card1->snapshot_width, 0);
  // The name's markup made no element: the only images are the two snapshots,
  // and the page's HTML holds the name escaped.
  EXPECT_EQ(browser.evaluate("document.querySelectorAll('img').length"), "2");
  EXPECT_EQ(browser.evaluate("document.querySelectorAll('img:not(.snapshot)').length"), "0");
  EXPECT_EQ(browser.evaluate("document.body.innerHTML.includes('&lt;img src=x onerror=alert(1)&gt; &amp; \"l2\"')"),
            "true");

  // The API agrees, and the replayed batch was dropped.
  const rice_test::HttpResponse api = http_get(base + "/api/lines");
  ASSERT_EQ(api.status, 200u);
  JsonParser* parser = json_parser_new();
  ASSERT_TRUE(json_parser_load_from_data(parser, api.body.c_str(), -1, nullptr)) << api.body;
  JsonArray* lines = json_object_get_array_member(json_node_get_object(json_parser_get_root(parser)), "lines");
  ASSERT_EQ(json_array_get_length(lines), 2u);
  for (guint i = 0; i < 2; ++i) {
    JsonObject* line = json_array_get_object_element(lines, i);
    const std::string name = json_object_get_string_member(line, "name");
    const LineOutput& expected = name == kPlainLine ? line1 : line2;
    ASSERT_TRUE(name == kPlainLine || name == kMarkupLine) << name;
    EXPECT_EQ(json_object_get_int_member(line, "batches"), static_cast<gint64>(expected.batch_lines.size())) << name;
    EXPECT_EQ(json_object_get_int_member(line, "duplicates"), name == kPlainLine ? 1 : 0) << name;
    EXPECT_EQ(json_object_get_int_member(json_object_get_object_member(line, "latest_batch"), "batch"),
              expected.last_batch);
    EXPECT_STREQ(json_object_get_string_member(line, "status"), "online");
  }
  g_object_unref(parser);
  // The snapshot route gives back the JPEG bytes; unknown paths are 404.
  char* escaped = g_uri_escape_string(kMarkupLine.c_str(), nullptr, FALSE);
  const rice_test::HttpResponse image = http_get(base + "/lines/" + escaped + "/image.jpg");
  g_free(escaped);
  EXPECT_EQ(image.status, 200u);
  EXPECT_TRUE(image.body == line2.last_jpeg);
  EXPECT_EQ(http_get(base + "/lines/nobody/image.jpg").status, 404u);
  EXPECT_EQ(http_get(base + "/etc/passwd").status, 404u);
  EXPECT_EQ(http_get(base + "/app.js/../../etc/passwd").status, 404u);

  // Line 2 stops: its client dies, the broker publishes its will, and the
  // open page turns it offline without a reload; line 1 stays online.
  line2_will.stop(SIGKILL);
  EXPECT_TRUE(browser.wait_for(card_shows(kMarkupLine, "offline", line2.last_batch), 20s))
      << browser.evaluate("document.body.innerText");
  cards = read_cards(browser);
  ASSERT_NE(card_named(cards, kPlainLine), nullptr);
  EXPECT_EQ(card_named(cards, kPlainLine)->status, "online");
  EXPECT_EQ(card_named(cards, kMarkupLine)->status, "offline");

  if (screenshot_env) {
    browser.screenshot(screenshot_env);
    std::printf("screenshot: %s\n", screenshot_env);
  }
  std::error_code ignored;
  fs::remove_all(folder, ignored);
}
