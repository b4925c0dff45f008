#include "mqtt_subscriber.h"

#include <mosquitto.h>

#include <stdexcept>

#include "topic_route.h"

namespace rice_dashboard {

namespace {

constexpr int kKeepAliveSeconds = 30;
constexpr unsigned kReconnectMinSeconds = 1;
constexpr unsigned kReconnectMaxSeconds = 30;

// mosquitto_lib_init once per process.
void init_library() {
  static const int result = mosquitto_lib_init();
  (void)result;
}

}  // namespace

MqttSubscriber::MqttSubscriber(const SubscriberConfig& config, GMainContext* context, MessageHandler message_handler,
                               ConnectionHandler connection_handler)
    : config_(config),
      context_(context),
      on_message_(std::move(message_handler)),
      on_connection_(std::move(connection_handler)) {
  init_library();
  client_ = mosquitto_new(nullptr, true, this);
  if (!client_) throw std::runtime_error("cannot create an MQTT client (out of memory)");
  mosquitto_int_option(client_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
  if (!config_.user.empty() &&
      mosquitto_username_pw_set(client_, config_.user.c_str(), config_.password.c_str()) != MOSQ_ERR_SUCCESS)
    throw std::runtime_error("cannot set the MQTT user name");
  if (config_.broker.tls) {
    const char* ca_file = config_.ca_file.empty() ? nullptr : config_.ca_file.c_str();
    const char* ca_path = config_.ca_file.empty() ? "/etc/ssl/certs" : nullptr;
    const int rc = mosquitto_tls_set(client_, ca_file, ca_path, nullptr, nullptr, nullptr);
    if (rc != MOSQ_ERR_SUCCESS)
      throw std::runtime_error("cannot use the CA " + (ca_file ? "file " + config_.ca_file : std::string("folder")) +
                               " for TLS: " + mosquitto_strerror(rc));
  }
  mosquitto_reconnect_delay_set(client_, kReconnectMinSeconds, kReconnectMaxSeconds, true);
  mosquitto_connect_callback_set(client_, on_connect);
  mosquitto_disconnect_callback_set(client_, on_disconnect);
  mosquitto_message_callback_set(client_, on_message);
}

MqttSubscriber::~MqttSubscriber() {
  mosquitto_disconnect(client_);
  mosquitto_loop_stop(client_, true);
  mosquitto_destroy(client_);
}

void MqttSubscriber::start() {
  // connect_async fails at once only for a bad host name; otherwise the
  // network thread keeps retrying.
  const int rc = mosquitto_connect_async(client_, config_.broker.host.c_str(), config_.broker.port, kKeepAliveSeconds);
  if (rc != MOSQ_ERR_SUCCESS)
    post([this, rc] {
      on_connection_(false,
                     "cannot reach " + rice::to_string(config_.broker) + ": " + mosquitto_strerror(rc) + " (retrying)");
    });
  const int loop = mosquitto_loop_start(client_);
  if (loop != MOSQ_ERR_SUCCESS)
    throw std::runtime_error(std::string("cannot start the MQTT thread: ") + mosquitto_strerror(loop));
}

void MqttSubscriber::post(std::function<void()> work) {
  auto* heap_work = new std::function<void()>(std::move(work));
  g_main_context_invoke_full(
      context_, G_PRIORITY_DEFAULT,
      [](gpointer data) -> gboolean {
        (*static_cast<std::function<void()>*>(data))();
        return G_SOURCE_REMOVE;
      },
      heap_work, [](gpointer data) { delete static_cast<std::function<void()>*>(data); });
}

void MqttSubscriber::on_connect(struct mosquitto* client, void* data, int rc) {
  auto* self = static_cast<MqttSubscriber*>(data);
  const std::string where = rice::to_string(self->config_.broker);
  if (rc != 0) {
    const std::string why = mosquitto_connack_string(rc);
    self->post([self, where, why] { self->on_connection_(false, where + " refused the connection: " + why); });
    return;
  }
  for (const std::string& filter : subscription_filters(self->config_.topic_prefix))
    mosquitto_subscribe(client, nullptr, filter.c_str(), 1);
  self->post([self, where] { self->on_connection_(true, "connected to " + where); });
}

void MqttSubscriber::on_disconnect(struct mosquitto*, void* data, int rc) {
  auto* self = static_cast<MqttSubscriber*>(data);
  const std::string where = rice::to_string(self->config_.broker);
  const std::string why = rc == 0 ? "disconnected" : std::string("lost: ") + mosquitto_strerror(rc) + " (retrying)";
  self->post([self, where, why] { self->on_connection_(false, where + " " + why); });
}

void MqttSubscriber::on_message(struct mosquitto*, void* data, const struct mosquitto_message* message) {
  auto* self = static_cast<MqttSubscriber*>(data);
  std::string topic = message->topic ? message->topic : "";
  std::string payload;
  if (message->payload && message->payloadlen > 0)
    payload.assign(static_cast<const char*>(message->payload), static_cast<size_t>(message->payloadlen));
  self->post([self, topic = std::move(topic), payload = std::move(payload)] { self->on_message_(topic, payload); });
}

}  // namespace rice_dashboard
