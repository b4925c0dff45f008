#include "dashboard_test_support.h"

#include <fcntl.h>
#include <gio/gio.h>
#include <libsoup/soup.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rice_test {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

pid_t spawn_process(const std::vector<std::string>& args, const std::string& log_file) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

int wait_process(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool ChildProcess::running() const {
  if (pid <= 0) return false;
  return waitpid(pid, nullptr, WNOHANG) == 0;
}

void ChildProcess::stop(int signal) {
  if (pid <= 0) return;
  kill(pid, signal);
  wait_process(pid, std::chrono::seconds(10));
  pid = -1;
}

bool loopback_port_accepts(int port) {
  GSocketClient* client = g_socket_client_new();
  GSocketConnection* connection =
      g_socket_client_connect_to_host(client, ("127.0.0.1:" + std::to_string(port)).c_str(), 0, nullptr, nullptr);
  const bool ok = connection != nullptr;
  if (connection) g_object_unref(connection);
  g_object_unref(client);
  return ok;
}

HttpResponse http_request(const std::string& method, const std::string& url) {
  SoupSession* session = soup_session_new_with_options("timeout", 10u, nullptr);
  SoupMessage* message = soup_message_new(method.c_str(), url.c_str());
  HttpResponse response;
  GError* error = nullptr;
  GBytes* bytes = soup_session_send_and_read(session, message, nullptr, &error);
  if (bytes) {
    gsize size = 0;
    const char* data = static_cast<const char*>(g_bytes_get_data(bytes, &size));
    response.body.assign(data, size);
    g_bytes_unref(bytes);
  }
  if (error) g_error_free(error);
  response.status = soup_message_get_status(message);
  SoupMessageHeaders* headers = soup_message_get_response_headers(message);
  const auto header = [headers](const char* name) {
    const char* value = soup_message_headers_get_one(headers, name);
    return std::string(value ? value : "");
  };
  response.content_type = header("Content-Type");
  response.content_security_policy = header("Content-Security-Policy");
  response.allow = header("Allow");
  g_object_unref(message);
  g_object_unref(session);
  return response;
}

}  // namespace rice_test
