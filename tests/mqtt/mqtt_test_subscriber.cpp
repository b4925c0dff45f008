#include "mqtt_test_subscriber.h"

#include <mosquitto.h>

#include <stdexcept>

namespace rice_test {
namespace {

struct LibraryInit {
  LibraryInit() { mosquitto_lib_init(); }
};

}  // namespace

MqttTestSubscriber::MqttTestSubscriber(int port, const std::string& topic_filter,
                                       const SubscriberOptions& options)
    : topic_filter_(topic_filter), qos_(options.qos) {
  static LibraryInit init;
  client_ = options.client_id.empty() ? mosquitto_new(nullptr, true, this)
                                      : mosquitto_new(options.client_id.c_str(), false, this);
  if (!client_) throw std::runtime_error("mosquitto_new failed");
  mosquitto_connect_callback_set(client_, &MqttTestSubscriber::on_connect);
  mosquitto_subscribe_callback_set(client_, &MqttTestSubscriber::on_subscribe);
  mosquitto_message_callback_set(client_, &MqttTestSubscriber::on_message);
  mosquitto_disconnect_callback_set(client_, &MqttTestSubscriber::on_disconnect);
  if (!options.user.empty()) {
    mosquitto_username_pw_set(client_, options.user.c_str(), options.password.c_str());
  }
  if (!options.ca_file.empty() &&
      mosquitto_tls_set(client_, options.ca_file.c_str(), nullptr, nullptr, nullptr, nullptr) != MOSQ_ERR_SUCCESS) {
    throw std::runtime_error("mosquitto_tls_set failed for " + options.ca_file);
  }
  if (mosquitto_connect(client_, "127.0.0.1", port, 30) != MOSQ_ERR_SUCCESS ||
      mosquitto_loop_start(client_) != MOSQ_ERR_SUCCESS) {
    mosquitto_destroy(client_);
    client_ = nullptr;
    throw std::runtime_error("test subscriber cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, std::chrono::seconds(10), [this] { return subscribed_ || connect_result_ > 0; }) ||
      !subscribed_) {
    lock.unlock();
    mosquitto_disconnect(client_);
    mosquitto_loop_stop(client_, true);
    mosquitto_destroy(client_);
    client_ = nullptr;
    throw std::runtime_error("test subscriber did not subscribe to " + topic_filter +
                             " (connect result " + std::to_string(connect_result_) + ")");
  }
}

MqttTestSubscriber::~MqttTestSubscriber() {
  if (!client_) return;
  // Stopping the loop thread cancels it (pthread_cancel); cancelled in the
  // middle of a send, it would leave libmosquitto's packet and lock behind
  // (the sanitizer build reports the leak). So first a clean disconnect,
  // seen through (at most 2 s): the loop is then quiet, about to end.
  mosquitto_disconnect(client_);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(2), [this] { return disconnected_; });
  }
  mosquitto_loop_stop(client_, true);
  mosquitto_destroy(client_);
}

void MqttTestSubscriber::on_disconnect(struct mosquitto*, void* self_ptr, int) {
  auto* self = static_cast<MqttTestSubscriber*>(self_ptr);
  {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->disconnected_ = true;
  }
  self->changed_.notify_all();
}

void MqttTestSubscriber::on_connect(struct mosquitto* client, void* self_ptr, int rc) {
  auto* self = static_cast<MqttTestSubscriber*>(self_ptr);
  {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->connect_result_ = rc;
    self->disconnected_ = false;
  }
  // Subscribing in the connect callback re-subscribes after a reconnect too.
  if (rc == 0) mosquitto_subscribe(client, nullptr, self->topic_filter_.c_str(), self->qos_);
  self->changed_.notify_all();
}

void MqttTestSubscriber::on_subscribe(struct mosquitto*, void* self_ptr, int, int, const int*) {
  auto* self = static_cast<MqttTestSubscriber*>(self_ptr);
  {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->subscribed_ = true;
  }
  self->changed_.notify_all();
}

void MqttTestSubscriber::on_message(struct mosquitto*, void* self_ptr, const struct mosquitto_message* message) {
  auto* self = static_cast<MqttTestSubscriber*>(self_ptr);
  ReceivedMessage received;
  received.topic = message->topic;
  received.payload.assign(static_cast<const char*>(message->payload), static_cast<size_t>(message->payloadlen));
  received.qos = message->qos;
  received.retained = message->retain;
  {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->messages_.push_back(std::move(received));
  }
  self->changed_.notify_all();
}

std::vector<ReceivedMessage> MqttTestSubscriber::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

bool MqttTestSubscriber::wait_for(const std::function<bool(const std::vector<ReceivedMessage>&)>& done,
                                  std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return done(messages_); });
}

}  // namespace rice_test
