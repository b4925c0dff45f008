#include "listen_address.h"

#include <cctype>
#include <stdexcept>

namespace rice_dashboard {

ListenAddress parse_listen_address(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("listen address '" + text + "': " + why + " (expected IP:PORT, e.g. 127.0.0.1:8080)");
  };
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos) throw fail("no port");
  std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string::npos) {
    throw fail("an IPv6 address goes in brackets, [::1]:8080");
  }
  if (host.empty()) throw fail("no host");
  if (port_text.empty() || port_text.size() > 5) throw fail("the port is not a number from 0 to 65535");
  for (char c : port_text)
    if (!std::isdigit(static_cast<unsigned char>(c))) throw fail("the port is not a number from 0 to 65535");
  const int port = std::stoi(port_text);
  if (port > 65535) throw fail("the port is not a number from 0 to 65535");
  return ListenAddress{host, port};
}

}  // namespace rice_dashboard
