#include "mqtt_test_broker.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace rice_test {
namespace {

constexpr const char* kMosquitto = "/usr/sbin/mosquitto";
constexpr const char* kMosquittoPasswd = "/usr/bin/mosquitto_passwd";

bool port_accepts(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  close(fd);
  return ok;
}

// Starts argv; its standard output and error go to output_file when given.
pid_t spawn(const std::vector<std::string>& argv, const std::string& output_file = "") {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!output_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  return pid;
}

// Waits for a child at most timeout; true when it exited.
bool wait_child(pid_t pid, std::chrono::milliseconds timeout, int* status) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const pid_t r = waitpid(pid, status, WNOHANG);
    if (r == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

void run_to_completion(const std::vector<std::string>& argv) {
  const pid_t pid = spawn(argv);
  int status = 0;
  if (!wait_child(pid, std::chrono::seconds(10), &status)) {
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    throw std::runtime_error(argv[0] + " did not finish within 10 s");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(argv[0] + " failed");
  }
}

std::string current_user_name() {
  const passwd* entry = getpwuid(geteuid());
  return entry ? entry->pw_name : "root";
}

}  // namespace

int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("socket() failed");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = 0;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    close(fd);
    throw std::runtime_error("cannot bind a free port on 127.0.0.1");
  }
  close(fd);
  return ntohs(address.sin_port);
}

MqttTestBroker::MqttTestBroker(const BrokerOptions& options) {
  std::string templ = (std::filesystem::temp_directory_path() / "rice-broker-XXXXXX").string();
  if (!mkdtemp(templ.data())) throw std::runtime_error("cannot create a temporary folder");
  folder_ = templ;
  port_ = free_loopback_port();
  write_configuration(options);
  start();
}

MqttTestBroker::~MqttTestBroker() {
  stop();
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

std::string MqttTestBroker::url() const {
  return std::string(tls_ ? "mqtts" : "mqtt") + "://127.0.0.1:" + std::to_string(port_);
}

void MqttTestBroker::write_configuration(const BrokerOptions& options) {
  config_file_ = folder_ + "/mosquitto.conf";
  log_file_ = folder_ + "/mosquitto.log";
  std::ofstream conf(config_file_);
  conf << "# Test broker: loopback only, its own log.\n"
       << "per_listener_settings false\n";
  if (options.persistence)
    conf << "persistence true\n"
         << "persistence_location " << folder_ << "/\n"
         << "autosave_interval " << options.autosave_interval_seconds << "\n"
         << "max_queued_messages 0\n";
  else
    conf << "persistence false\n";
  conf
       // Started as root, mosquitto would switch to user "mosquitto", who
       // cannot read this test's private folder: stay the test's own user.
       << "user " << current_user_name() << "\n"
       << "log_dest file " << log_file_ << "\n"
       << "log_type all\n"
       << "listener " << port_ << " 127.0.0.1\n";
  if (options.user.empty()) {
    conf << "allow_anonymous true\n";
  } else {
    const std::string password_file = folder_ + "/passwords";
    run_to_completion({kMosquittoPasswd, "-c", "-b", password_file, options.user, options.password});
    conf << "allow_anonymous false\n"
         << "password_file " << password_file << "\n";
  }
  if (!options.cert_file.empty()) {
    tls_ = true;
    conf << "cafile " << options.ca_file << "\n"
         << "certfile " << options.cert_file << "\n"
         << "keyfile " << options.key_file << "\n"
         << "require_certificate false\n";
  }
  if (!conf) throw std::runtime_error("cannot write " + config_file_);
}

void MqttTestBroker::start() {
  if (pid_ > 0) return;
  pid_ = spawn({kMosquitto, "-c", config_file_}, folder_ + "/mosquitto.out");
  wait_until_listening();
}

void MqttTestBroker::wait_until_listening() {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("mosquitto exited at start; its log:\n" + log());
    }
    if (port_accepts(port_)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill();
  throw std::runtime_error("mosquitto did not listen on 127.0.0.1:" + std::to_string(port_) +
                           " within 10 s; its log:\n" + log());
}

void MqttTestBroker::stop() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  if (!wait_child(pid_, std::chrono::seconds(5), &status)) {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }
  pid_ = -1;
}

void MqttTestBroker::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

std::string MqttTestBroker::log() const {
  std::ifstream in(log_file_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rice_test

namespace rice_test {

bool MqttTestBroker::wait_for_save(std::chrono::milliseconds timeout) const {
  return wait_for_save_after(nullptr, timeout);
}

bool MqttTestBroker::save_now(std::chrono::milliseconds timeout) const {
  if (pid_ <= 0) return false;
  return wait_for_save_after([this] { ::kill(pid_, SIGUSR1); }, timeout);
}

bool MqttTestBroker::wait_for_save_after(const std::function<void()>& ask, std::chrono::milliseconds timeout) const {
  const std::filesystem::path db = std::filesystem::path(folder_) / "mosquitto.db";
  std::error_code ec;
  const auto before = std::filesystem::last_write_time(db, ec);
  const bool had_one = !ec;
  if (ask) ask();
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::error_code now_ec;
    const auto now = std::filesystem::last_write_time(db, now_ec);
    if (!now_ec && (!had_one || now != before)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace rice_test
