#include "io/broker_address.h"

#include <stdexcept>

namespace rice {
namespace {

[[noreturn]] void reject(const std::string& text, const std::string& why) {
  throw std::invalid_argument("broker address \"" + text + "\": " + why +
                              " (expected mqtt://host:port or mqtts://host:port)");
}

}  // namespace

BrokerAddress parse_broker_address(const std::string& text) {
  BrokerAddress address;
  std::string rest;
  if (text.rfind("mqtt://", 0) == 0) {
    rest = text.substr(7);
    address.port = kMqttDefaultPort;
  } else if (text.rfind("mqtts://", 0) == 0) {
    rest = text.substr(8);
    address.tls = true;
    address.port = kMqttsDefaultPort;
  } else {
    reject(text, "the scheme must be mqtt:// or mqtts://");
  }
  if (rest.find_first_of("/?#@") != std::string::npos) {
    reject(text, "a path, query or user part is not allowed (credentials go in credentials-file)");
  }
  std::string port_text;
  if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
    const auto close = rest.find(']');
    if (close == std::string::npos) reject(text, "an IPv6 address needs its closing ]");
    address.host = rest.substr(1, close - 1);
    const std::string after = rest.substr(close + 1);
    if (!after.empty()) {
      if (after.front() != ':') reject(text, "only :port may follow the host");
      port_text = after.substr(1);
      if (port_text.empty()) reject(text, "the port is empty");
    }
  } else {
    const auto colon = rest.rfind(':');
    address.host = rest.substr(0, colon);
    if (colon != std::string::npos) {
      port_text = rest.substr(colon + 1);
      if (port_text.empty()) reject(text, "the port is empty");
    }
  }
  if (address.host.empty()) reject(text, "the host is missing");
  if (!port_text.empty()) {
    if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos) {
      reject(text, "the port \"" + port_text + "\" is not a number");
    }
    const int port = std::stoi(port_text);
    if (port < 1 || port > 65535) reject(text, "the port must be 1 to 65535");
    address.port = port;
  }
  return address;
}

std::string to_string(const BrokerAddress& address) {
  const bool ipv6 = address.host.find(':') != std::string::npos;
  return std::string(address.tls ? "mqtts://" : "mqtt://") + (ipv6 ? "[" + address.host + "]" : address.host) +
         ":" + std::to_string(address.port);
}

}  // namespace rice
