#include "io/broker_address.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace rice;

namespace {
// The message of the exception parse_broker_address throws for text.
std::string rejection(const std::string& text) {
  try {
    parse_broker_address(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(BrokerAddress, PlainAndTlsWithTheirDefaultPorts) {
  const BrokerAddress plain = parse_broker_address("mqtt://broker.mill.local");
  EXPECT_EQ(plain.host, "broker.mill.local");
  EXPECT_EQ(plain.port, 1883);
  EXPECT_FALSE(plain.tls);
  const BrokerAddress tls = parse_broker_address("mqtts://10.0.0.5");
  EXPECT_EQ(tls.host, "10.0.0.5");
  EXPECT_EQ(tls.port, 8883);
  EXPECT_TRUE(tls.tls);
}

TEST(BrokerAddress, ExplicitPortAndIpv6) {
  EXPECT_EQ(parse_broker_address("mqtt://127.0.0.1:41883").port, 41883);
  const BrokerAddress v6 = parse_broker_address("mqtts://[::1]:9000");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 9000);
  EXPECT_EQ(to_string(v6), "mqtts://[::1]:9000");
  EXPECT_EQ(to_string(parse_broker_address("mqtt://h")), "mqtt://h:1883");
}

TEST(BrokerAddress, RejectsWhatIsNotABrokerAddressAndSaysWhy) {
  EXPECT_NE(rejection("tcp://h:1883").find("scheme"), std::string::npos);
  EXPECT_NE(rejection("h:1883").find("\"h:1883\""), std::string::npos);
  EXPECT_NE(rejection("mqtt://").find("host is missing"), std::string::npos);
  EXPECT_NE(rejection("mqtt://:1883").find("host is missing"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:").find("port is empty"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:0").find("1 to 65535"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:65536").find("1 to 65535"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:18x3").find("not a number"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:99999999999").find("not a number"), std::string::npos);
  EXPECT_NE(rejection("mqtt://user:pw@h").find("credentials-file"), std::string::npos);
  EXPECT_NE(rejection("mqtt://h:1883/topic").find("path"), std::string::npos);
  EXPECT_NE(rejection("mqtt://[::1").find("closing ]"), std::string::npos);
}
