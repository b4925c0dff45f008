// Where the dashboard's HTTP server listens: "IP:port" or "[IPv6]:port".
#pragma once

#include <string>

namespace rice_dashboard {

struct ListenAddress {
  std::string host = "127.0.0.1";  // an IP literal, not a name
  int port = 8080;
};

// Throws std::invalid_argument naming the text and what is wrong: no port,
// a port outside 0..65535 (0 = any free port), an empty host. Whether host
// is a valid IP literal is checked when the server binds.
ListenAddress parse_listen_address(const std::string& text);

}  // namespace rice_dashboard
