// The dashboard's MQTT side: a libmosquitto client in its own network
// thread that subscribes to <prefix>/+/batch|status|health|image and hands
// every message to the GLib main context, so the line model and the HTTP
// server only ever run on the main loop's thread.
#pragma once

#include <glib.h>

#include <functional>
#include <string>

#include "io/broker_address.h"

struct mosquitto;
struct mosquitto_message;

namespace rice_dashboard {

struct SubscriberConfig {
  rice::BrokerAddress broker;
  std::string user;  // empty = anonymous
  std::string password;
  std::string ca_file;  // TLS: the CA to trust; empty = the system's CAs
  std::string topic_prefix = "rice";
};

class MqttSubscriber {
 public:
  using MessageHandler = std::function<void(const std::string& topic, const std::string& payload)>;
  // connected, and a sentence for the page and the log.
  using ConnectionHandler = std::function<void(bool connected, const std::string& message)>;

  // The handlers run on context's thread. Throws std::runtime_error when the
  // client cannot be set up (TLS files unreadable, out of memory).
  MqttSubscriber(const SubscriberConfig& config, GMainContext* context, MessageHandler message_handler,
                 ConnectionHandler connection_handler);
  ~MqttSubscriber();  // disconnects and joins the network thread
  MqttSubscriber(const MqttSubscriber&) = delete;
  MqttSubscriber& operator=(const MqttSubscriber&) = delete;

  // Starts connecting in the background; reconnects by itself (1 s to 30 s).
  void start();

 private:
  static void on_connect(struct mosquitto*, void* self, int rc);
  static void on_disconnect(struct mosquitto*, void* self, int rc);
  static void on_message(struct mosquitto*, void* self, const struct mosquitto_message* message);
  void post(std::function<void()> work);  // runs work on the main context

  SubscriberConfig config_;
  GMainContext* context_;
  MessageHandler on_message_;
  ConnectionHandler on_connection_;
  struct mosquitto* client_ = nullptr;
};

}  // namespace rice_dashboard
