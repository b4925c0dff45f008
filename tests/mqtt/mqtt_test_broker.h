// A Mosquitto broker that a test starts itself: its own configuration in a
// temporary folder, a free port on 127.0.0.1, never the system's broker.
// Optional password file and TLS (a test CA made with openssl, test_ca.h).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <sys/types.h>

namespace rice_test {

struct BrokerOptions {
  // User and password the broker accepts; empty = anonymous clients allowed.
  std::string user;
  std::string password;
  // TLS: the broker listens with this CA's server certificate and key
  // (files from make_test_ca); empty = plain MQTT.
  std::string ca_file;
  std::string cert_file;
  std::string key_file;
  // Keep sessions on disk (saved every autosave_interval_seconds, on
  // save_now() and at a clean stop), so that a subscriber with a persistent
  // session (SubscriberOptions::client_id) gets, after a restart, what was
  // published while it reconnected, as far as the last save holds it.
  bool persistence = false;
  // Mosquitto's autosave_interval; its own default is 1800 s. What the broker
  // acknowledged since its last save dies with it when it is killed.
  int autosave_interval_seconds = 1;
};

// A free TCP port on 127.0.0.1 (bound to port 0, read back, released).
int free_loopback_port();

class MqttTestBroker {
 public:
  // Writes the configuration into a fresh temporary folder and starts
  // /usr/sbin/mosquitto; returns once the port accepts connections (at most
  // a few seconds) or throws std::runtime_error with the broker's log.
  explicit MqttTestBroker(const BrokerOptions& options = {});
  ~MqttTestBroker();  // stops the broker and removes the folder
  MqttTestBroker(const MqttTestBroker&) = delete;
  MqttTestBroker& operator=(const MqttTestBroker&) = delete;

  int port() const { return port_; }
  std::string url() const;  // mqtt://127.0.0.1:PORT or mqtts://…
  const std::string& folder() const { return folder_; }
  bool running() const { return pid_ > 0; }

  void stop();     // SIGTERM, bounded wait, then SIGKILL
  void kill();     // SIGKILL: the broker dies without a clean shutdown
  void start();    // (re)starts on the same port with the same configuration
  std::string log() const;  // the broker's log file so far
  // With persistence: waits (at most timeout) until the broker has saved its
  // database after this call, so that what it holds now (a subscriber's
  // session) survives a kill. False if no save came.
  bool wait_for_save(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) const;
  // With persistence: asks the broker to save now (SIGUSR1) and waits for the
  // save as wait_for_save does. False if no save came.
  bool save_now(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) const;

 private:
  void write_configuration(const BrokerOptions& options);
  bool wait_for_save_after(const std::function<void()>& ask, std::chrono::milliseconds timeout) const;
  void wait_until_listening();

  std::string folder_;
  std::string config_file_;
  std::string log_file_;
  bool tls_ = false;
  int port_ = 0;
  pid_t pid_ = -1;
};

}  // namespace rice_test
