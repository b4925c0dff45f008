// A libmosquitto client that subscribes to a topic filter and keeps every
// message it receives, for tests to wait on and inspect.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

struct mosquitto;
struct mosquitto_message;

namespace rice_test {

struct ReceivedMessage {
  std::string topic;
  std::string payload;
  int qos = 0;
  bool retained = false;
};

struct SubscriberOptions {
  std::string user;
  std::string password;
  std::string ca_file;  // TLS when set
  int qos = 1;
  // Set: a persistent session under this client id (clean session off), so
  // that a broker with persistence keeps QoS 1 messages for it while it
  // reconnects; empty: a clean session with a random id.
  std::string client_id;
};

class MqttTestSubscriber {
 public:
  // Connects to 127.0.0.1:port and subscribes to topic_filter; throws
  // std::runtime_error if the connection or the subscription fails within 10 s.
  MqttTestSubscriber(int port, const std::string& topic_filter, const SubscriberOptions& options = {});
  ~MqttTestSubscriber();
  MqttTestSubscriber(const MqttTestSubscriber&) = delete;
  MqttTestSubscriber& operator=(const MqttTestSubscriber&) = delete;

  std::vector<ReceivedMessage> messages() const;
  // Waits until done(messages) holds or the timeout passes; returns done's value.
  bool wait_for(const std::function<bool(const std::vector<ReceivedMessage>&)>& done,
                std::chrono::milliseconds timeout) const;

 private:
  static void on_connect(struct mosquitto*, void* self, int rc);
  static void on_subscribe(struct mosquitto*, void* self, int, int, const int*);
  static void on_message(struct mosquitto*, void* self, const struct mosquitto_message* message);
  static void on_disconnect(struct mosquitto*, void* self, int rc);

  struct mosquitto* client_ = nullptr;
  std::string topic_filter_;
  int qos_ = 1;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<ReceivedMessage> messages_;
  int connect_result_ = -1;
  bool subscribed_ = false;
  bool disconnected_ = false;  // since the last connection
};

}  // namespace rice_test
