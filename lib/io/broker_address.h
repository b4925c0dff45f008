// Where an MQTT broker is: "mqtt://host:port" or "mqtts://host:port" (TLS),
// as ricepublish's broker property and rice-dashboard's --broker take it.
#pragma once

#include <string>

namespace rice {

struct BrokerAddress {
  std::string host;
  int port = 1883;
  bool tls = false;
};

constexpr int kMqttDefaultPort = 1883;   // IANA, MQTT
constexpr int kMqttsDefaultPort = 8883;  // IANA, MQTT over TLS

// Parses "mqtt://host[:port]" or "mqtts://host[:port]" (the port defaults to
// 1883 and 8883). Throws std::invalid_argument naming the text and what is
// wrong: another scheme, no host, a port that is not 1..65535, a path.
BrokerAddress parse_broker_address(const std::string& text);

// "mqtt://host:port" / "mqtts://host:port", for logs and messages.
std::string to_string(const BrokerAddress& address);

}  // namespace rice
