#include "headless_chromium.h"

#include <fcntl.h>
#include <json-glib/json-glib.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "io/json_writer.h"

extern char** environ;

namespace rice_test {

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";

struct ParserUnref {
  void operator()(JsonParser* parser) const { g_object_unref(parser); }
};
using Parser = std::unique_ptr<JsonParser, ParserUnref>;

Parser parse(const std::string& text) {
  Parser parser(json_parser_new());
  GError* error = nullptr;
  if (!json_parser_load_from_data(parser.get(), text.c_str(), static_cast<gssize>(text.size()), &error)) {
    std::string why = error->message;
    g_error_free(error);
    throw std::runtime_error("chromium sent something that is not JSON: " + why);
  }
  return parser;
}

std::string to_json(JsonNode* node) {
  gchar* text = json_to_string(node, FALSE);
  std::string out = text;
  g_free(text);
  return out;
}

void write_all(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("chromium's pipe closed");
    done += static_cast<size_t>(n);
  }
}

}  // namespace

HeadlessChromium::HeadlessChromium(int width, int height, std::chrono::milliseconds timeout) : timeout_(timeout) {
  char folder_template[] = "/tmp/rice-chromium-XXXXXX";
  if (!mkdtemp(folder_template)) throw std::runtime_error("cannot make a temporary folder for chromium");
  folder_ = folder_template;
  int to_pipe[2], from_pipe[2];
  if (pipe(to_pipe) != 0 || pipe(from_pipe) != 0) throw std::runtime_error("cannot make pipes for chromium");

  const std::string profile = "--user-data-dir=" + folder_ + "/profile";
  const std::string window = "--window-size=" + std::to_string(width) + "," + std::to_string(height);
  std::vector<std::string> args = {kChromium,
                                   "--headless=new",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--remote-debugging-pipe",
                                   "--no-first-run",
                                   "--no-default-browser-check",
                                   "--hide-scrollbars",
                                   "--disable-extensions",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--mute-audio",
                                   profile,
                                   window,
                                   "about:blank"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log_file = folder_ + "/chromium.log";
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, to_pipe[0], 3);    // chromium reads commands on 3
  posix_spawn_file_actions_adddup2(&actions, from_pipe[1], 4);  // and writes answers on 4
  for (int fd : {to_pipe[1], from_pipe[0]}) posix_spawn_file_actions_addclose(&actions, fd);
  // Its own process group, so that closing reaches every chromium process.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int rc = posix_spawn(&pid_, kChromium, &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close(to_pipe[0]);
  close(from_pipe[1]);
  to_browser_ = to_pipe[1];
  from_browser_ = from_pipe[0];
  if (rc != 0) {
    pid_ = -1;
    close(to_browser_);
    close(from_browser_);
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
    throw std::runtime_error(std::string("cannot start ") + kChromium + ": " + std::strerror(rc));
  }
  // A write to the pipe of a chromium that died must be an error, not SIGPIPE.
  signal(SIGPIPE, SIG_IGN);

  try {
    attach(width, height);
  } catch (...) {
    // No destructor runs for a constructor that throws: stop chromium here.
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    close(to_browser_);
    close(from_browser_);
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
    throw;
  }
}

void HeadlessChromium::attach(int width, int height) {
  // The page chromium opened on about:blank, and a session attached to it.
  Parser targets = parse(call("Target.getTargets", "{}", false));
  JsonArray* infos =
      json_object_get_array_member(json_node_get_object(json_parser_get_root(targets.get())), "targetInfos");
  std::string target_id;
  for (guint i = 0; infos && i < json_array_get_length(infos); ++i) {
    JsonObject* info = json_array_get_object_element(infos, i);
    if (std::string(json_object_get_string_member(info, "type")) == "page")
      target_id = json_object_get_string_member(info, "targetId");
  }
  if (target_id.empty()) throw std::runtime_error("chromium opened no page; its log:\n" + log());
  Parser attached = parse(call("Target.attachToTarget",
                               "{\"targetId\":" + rice::json_quote(target_id.c_str()) + ",\"flatten\":true}", false));
  session_id_ = json_object_get_string_member(json_node_get_object(json_parser_get_root(attached.get())), "sessionId");
  call("Emulation.setDeviceMetricsOverride", "{\"width\":" + std::to_string(width) + ",\"height\":" +
                                                 std::to_string(height) + ",\"deviceScaleFactor\":1,\"mobile\":false}");
}

HeadlessChromium::~HeadlessChromium() {
  if (pid_ > 0) {
    try {
      call("Browser.close", "{}", false);
    } catch (const std::exception&) {
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (waitpid(pid_, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(-pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(-pid_, SIGKILL);  // helpers left in the group, if any
  }
  if (to_browser_ >= 0) close(to_browser_);
  if (from_browser_ >= 0) close(from_browser_);
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

std::string HeadlessChromium::log() const {
  std::ifstream in(folder_ + "/chromium.log");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string HeadlessChromium::read_message(std::chrono::steady_clock::time_point deadline) {
  while (true) {
    const size_t end = pending_.find('\0');
    if (end != std::string::npos) {
      std::string message = pending_.substr(0, end);
      pending_.erase(0, end + 1);
      return message;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("chromium did not answer in time; its log:\n" + log());
    pollfd fd{from_browser_, POLLIN, 0};
    const int ready = poll(&fd, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[65536];
    const ssize_t n = read(from_browser_, buffer, sizeof buffer);
    if (n <= 0) throw std::runtime_error("chromium closed its pipe; its log:\n" + log());
    pending_.append(buffer, static_cast<size_t>(n));
  }
}

std::string HeadlessChromium::call(const std::string& method, const std::string& params, bool page) {
  const int id = next_id_++;
  std::string message =
      "{\"id\":" + std::to_string(id) + ",\"method\":" + rice::json_quote(method.c_str()) + ",\"params\":" + params;
  if (page) message += ",\"sessionId\":" + rice::json_quote(session_id_.c_str());
  message += "}";
  message.push_back('\0');
  write_all(to_browser_, message);
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  while (true) {
    const std::string answer = read_message(deadline);
    Parser parser = parse(answer);
    JsonObject* object = json_node_get_object(json_parser_get_root(parser.get()));
    if (!json_object_has_member(object, "id") || json_object_get_int_member(object, "id") != id) continue;  // an event
    if (json_object_has_member(object, "error"))
      throw std::runtime_error(method + " failed: " + to_json(json_object_get_member(object, "error")));
    return json_object_has_member(object, "result") ? to_json(json_object_get_member(object, "result")) : "{}";
  }
}

void HeadlessChromium::navigate(const std::string& url) {
  call("Page.navigate", "{\"url\":" + rice::json_quote(url.c_str()) + "}");
  if (!wait_for("document.readyState === 'complete' && location.href !== 'about:blank'", timeout_))
    throw std::runtime_error("the page " + url + " did not load in time");
}

std::string HeadlessChromium::evaluate(const std::string& expression) {
  Parser parser = parse(
      call("Runtime.evaluate", "{\"expression\":" + rice::json_quote(expression.c_str()) + ",\"returnByValue\":true}"));
  JsonObject* result = json_node_get_object(json_parser_get_root(parser.get()));
  if (json_object_has_member(result, "exceptionDetails"))
    throw std::runtime_error("the page threw on " + expression + ": " +
                             to_json(json_object_get_member(result, "exceptionDetails")));
  JsonObject* remote = json_object_get_object_member(result, "result");
  if (!json_object_has_member(remote, "value")) return "null";  // undefined
  return to_json(json_object_get_member(remote, "value"));
}

bool HeadlessChromium::wait_for(const std::string& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (evaluate("Boolean(" + condition + ")") == "true") return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void HeadlessChromium::screenshot(const std::string& png_path) {
  Parser metrics = parse(call("Page.getLayoutMetrics", "{}"));
  JsonObject* size =
      json_object_get_object_member(json_node_get_object(json_parser_get_root(metrics.get())), "cssContentSize");
  const double width = json_object_get_double_member(size, "width");
  const double height = json_object_get_double_member(size, "height");
  Parser shot = parse(call("Page.captureScreenshot",
                           "{\"format\":\"png\",\"captureBeyondViewport\":true,\"clip\":{\"x\":0,\"y\":0,\"width\":" +
                               std::to_string(width) + ",\"height\":" + std::to_string(height) + ",\"scale\":1}}"));
  const char* base64 = json_object_get_string_member(json_node_get_object(json_parser_get_root(shot.get())), "data");
  gsize length = 0;
  guchar* png = g_base64_decode(base64, &length);
  std::ofstream out(png_path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png), static_cast<std::streamsize>(length));
  g_free(png);
  if (!out) throw std::runtime_error("cannot write " + png_path);
}

}  // namespace rice_test
