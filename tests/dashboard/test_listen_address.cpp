#include <gtest/gtest.h>

#include <stdexcept>

#include "listen_address.h"

using namespace rice_dashboard;

TEST(ListenAddress, ReadsIpv4AndBracketedIpv6) {
  ListenAddress a = parse_listen_address("127.0.0.1:8080");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
  a = parse_listen_address("[::1]:0");
  EXPECT_EQ(a.host, "::1");
  EXPECT_EQ(a.port, 0);
  EXPECT_EQ(parse_listen_address("0.0.0.0:65535").port, 65535);
}

TEST(ListenAddress, RefusesWithTheReason) {
  const auto message = [](const char* text) {
    try {
      parse_listen_address(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("127.0.0.1").find("no port"), std::string::npos);
  EXPECT_NE(message(":8080").find("no host"), std::string::npos);
  EXPECT_NE(message("127.0.0.1:65536").find("0 to 65535"), std::string::npos);
  EXPECT_NE(message("127.0.0.1:80a").find("0 to 65535"), std::string::npos);
  EXPECT_NE(message("127.0.0.1:").find("0 to 65535"), std::string::npos);
  EXPECT_NE(message("::1:8080").find("brackets"), std::string::npos);
  EXPECT_NE(message("127.0.0.1").find("'127.0.0.1'"), std::string::npos);
}
