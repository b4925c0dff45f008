// What the rice-dashboard tests share: child processes that are always
// stopped, an HTTP GET, a port check.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace rice_test {

std::string read_text_file(const std::string& path);

// Starts args (looked up in PATH), stdout and stderr appended to log_file;
// throws std::runtime_error when it cannot start.
pid_t spawn_process(const std::vector<std::string>& args, const std::string& log_file);

// Waits for pid up to timeout (then kills it); returns its exit code, or -1
// when it was killed or died of a signal.
int wait_process(pid_t pid, std::chrono::seconds timeout);

// A child process stopped at the end of the scope, whatever happened.
struct ChildProcess {
  pid_t pid = -1;
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(15); }
  bool running() const;   // still alive (not exited)
  void stop(int signal);  // signal, then a bounded wait, then SIGKILL
};

bool loopback_port_accepts(int port);

struct HttpResponse {
  unsigned status = 0;  // 0 when no answer
  std::string body;
  std::string content_type;
  std::string content_security_policy;
  std::string allow;
};
// method (GET, HEAD, POST, …) with an empty body; 10 s timeout.
HttpResponse http_request(const std::string& method, const std::string& url);
inline HttpResponse http_get(const std::string& url) { return http_request("GET", url); }

}  // namespace rice_test
