// The test broker and subscriber that the MQTT tests build on: they must
// carry messages, survive a broker restart, refuse a wrong password and
// speak TLS with the test CA (and refuse a client trusting another CA).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "mqtt_test_broker.h"
#include "mqtt_test_subscriber.h"
#include "test_ca.h"

using namespace rice_test;
using namespace std::chrono_literals;

namespace {

// mosquitto_pub's exit status (0 = published); -q 1 waits for the PUBACK.
int publish(const MqttTestBroker& broker, const std::string& topic, const std::string& payload,
            const std::string& extra = "") {
  const std::string command = "timeout 10 mosquitto_pub -h 127.0.0.1 -p " + std::to_string(broker.port()) +
                              " -q 1 -t '" + topic + "' -m '" + payload + "' " + extra + " 2>/dev/null";
  return std::system(command.c_str());
}

bool has_payload(const std::vector<ReceivedMessage>& messages, const std::string& payload) {
  for (const auto& m : messages) {
    if (m.payload == payload) return true;
  }
  return false;
}

std::string temporary_folder() {
  std::string templ = (std::filesystem::temp_directory_path() / "rice-ca-XXXXXX").string();
  if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp");
  return templ;
}

}  // namespace

TEST(MqttTestBroker, CarriesAMessageOnALoopbackPortOfItsOwn) {
  MqttTestBroker broker;
  EXPECT_GT(broker.port(), 0);
  EXPECT_EQ(broker.url(), "mqtt://127.0.0.1:" + std::to_string(broker.port()));
  MqttTestSubscriber subscriber(broker.port(), "rice/#");
  ASSERT_EQ(publish(broker, "rice/line-1/batch", "hello"), 0);
  EXPECT_TRUE(subscriber.wait_for([](const auto& m) { return has_payload(m, "hello"); }, 5s));
  EXPECT_EQ(subscriber.messages().at(0).topic, "rice/line-1/batch");
}

TEST(MqttTestBroker, RestartsOnTheSamePortAndTheSubscriberReconnects) {
  MqttTestBroker broker;
  MqttTestSubscriber subscriber(broker.port(), "rice/#");
  broker.kill();
  EXPECT_FALSE(broker.running());
  EXPECT_NE(publish(broker, "rice/x", "while-down"), 0);
  broker.start();
  // The subscriber's loop reconnects (backoff starts at one second).
  bool delivered = false;
  for (int attempt = 0; attempt < 20 && !delivered; ++attempt) {
    ASSERT_EQ(publish(broker, "rice/x", "after-" + std::to_string(attempt)), 0);
    delivered = subscriber.wait_for([](const auto& m) { return !m.empty(); }, 500ms);
  }
  EXPECT_TRUE(delivered);
  EXPECT_FALSE(has_payload(subscriber.messages(), "while-down"));
}

TEST(MqttTestBroker, AcceptsItsUserAndRefusesAWrongPassword) {
  BrokerOptions options;
  options.user = "mill";
  options.password = "s3cret";
  MqttTestBroker broker(options);
  EXPECT_NE(publish(broker, "rice/x", "anonymous"), 0);
  EXPECT_NE(publish(broker, "rice/x", "wrong", "-u mill -P nope"), 0);
  EXPECT_EQ(publish(broker, "rice/x", "right", "-u mill -P s3cret"), 0);
}

TEST(MqttTestBroker, SpeaksTlsWithTheTestCaAndRefusesAnotherCa) {
  const std::string folder = temporary_folder();
  const std::string other_folder = temporary_folder();
  const TestCa ca = make_test_ca(folder);
  const TestCa other = make_test_ca(other_folder, "another CA");
  BrokerOptions options;
  options.ca_file = ca.ca_file;
  options.cert_file = ca.cert_file;
  options.key_file = ca.key_file;
  MqttTestBroker broker(options);
  EXPECT_EQ(broker.url().rfind("mqtts://127.0.0.1:", 0), 0u);
  SubscriberOptions tls;
  tls.ca_file = ca.ca_file;
  MqttTestSubscriber subscriber(broker.port(), "rice/#", tls);
  EXPECT_EQ(publish(broker, "rice/x", "over-tls", "--cafile " + ca.ca_file), 0);
  EXPECT_TRUE(subscriber.wait_for([](const auto& m) { return has_payload(m, "over-tls"); }, 5s));
  EXPECT_NE(publish(broker, "rice/x", "untrusted", "--cafile " + other.ca_file), 0);
  EXPECT_NE(publish(broker, "rice/x", "plain"), 0);
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(other_folder);
}
