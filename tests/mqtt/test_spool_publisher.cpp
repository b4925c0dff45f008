// The publisher alone (no GStreamer): spool lines reach the broker in order
// and leave the spool only once acknowledged; lines spooled while the broker
// is down go out when it is back; a publisher stopped while the broker is
// away leaves its lines in the spool; the status topic says online/offline;
// acknowledged lines stay for the resend window, go out again, in order,
// after a reconnection, and leave once the window is over.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "mqtt/spool_publisher.h"
#include "mqtt_test_broker.h"
#include "mqtt_test_subscriber.h"

using namespace rice_test;
using namespace std::chrono_literals;

namespace {

struct Spool {
  std::string folder;
  std::mutex mutex;
  std::unique_ptr<rice::LineSpool> spool;
  Spool() {
    std::string templ = (std::filesystem::temp_directory_path() / "rice-publisher-XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp");
    folder = templ;
    spool = std::make_unique<rice::LineSpool>(folder + "/spool", 1 << 20);
  }
  ~Spool() {
    spool.reset();
    std::filesystem::remove_all(folder);
  }
  void append(const std::string& topic, const std::string& payload) {
    std::lock_guard<std::mutex> lock(mutex);
    spool->append(rice::spool_entry(topic, payload));
  }
  size_t undelivered() {
    std::lock_guard<std::mutex> lock(mutex);
    return spool->undelivered_lines();
  }
  size_t kept() {
    std::lock_guard<std::mutex> lock(mutex);
    return spool->kept_lines();
  }
};

rice::PublisherSettings settings_for(const MqttTestBroker& broker) {
  rice::PublisherSettings s;
  s.broker = rice::parse_broker_address(broker.url());
  s.client_id = "test-publisher";
  s.status_topic = "t/status";
  return s;
}

std::vector<std::string> payloads(const std::vector<ReceivedMessage>& messages, const std::string& topic) {
  std::vector<std::string> out;
  for (const auto& m : messages)
    if (m.topic == topic) out.push_back(m.payload);
  return out;
}

bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

}  // namespace

TEST(SpoolPublisher, SendsTheSpoolInOrderAndEmptiesItOnAcknowledgement) {
  MqttTestBroker broker;
  MqttTestSubscriber subscriber(broker.port(), "t/#");
  Spool spool;
  for (int i = 0; i < 100; ++i) spool.append("t/batch", "line " + std::to_string(i));
  rice::SpoolPublisher publisher(settings_for(broker), *spool.spool, spool.mutex, nullptr);
  publisher.start();
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return payloads(m, "t/batch").size() >= 100; }, 10s));
  const auto got = payloads(subscriber.messages(), "t/batch");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(got[i], "line " + std::to_string(i));
  EXPECT_TRUE(eventually([&] { return spool.undelivered() == 0; }, 5s));
  EXPECT_EQ(payloads(subscriber.messages(), "t/status").front(), "online");
  publisher.stop(1000ms);
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return payloads(m, "t/status").size() >= 2; }, 5s));
  EXPECT_EQ(payloads(subscriber.messages(), "t/status").back(), "offline");
}

TEST(SpoolPublisher, LinesSpooledWhileTheBrokerIsDownGoOutWhenItIsBack) {
  BrokerOptions persistent;  // the subscriber's session outlives the kill, so it misses nothing
  persistent.persistence = true;
  MqttTestBroker broker(persistent);
  SubscriberOptions session;
  session.client_id = "test-spool-collector";
  MqttTestSubscriber subscriber(broker.port(), "t/batch", session);
  ASSERT_TRUE(broker.wait_for_save());  // the subscriber's session is on disk before the first kill
  Spool spool;
  std::vector<rice::PublisherNotice::Kind> notices;
  std::mutex notices_mutex;
  rice::SpoolPublisher publisher(settings_for(broker), *spool.spool, spool.mutex, [&](const rice::PublisherNotice& n) {
    std::lock_guard<std::mutex> lock(notices_mutex);
    notices.push_back(n.kind);
  });
  publisher.start();
  ASSERT_TRUE(eventually([&] { return publisher.connected(); }, 5s));
  broker.kill();
  for (int i = 0; i < 20; ++i) spool.append("t/batch", "while down " + std::to_string(i));
  EXPECT_EQ(spool.undelivered(), 20u);  // nothing acknowledged them
  broker.start();
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return payloads(m, "t/batch").size() >= 20; }, 20s))
      << payloads(subscriber.messages(), "t/batch").size() << " arrived, " << spool.undelivered()
      << " undelivered, connections " << publisher.connections();
  EXPECT_EQ(payloads(subscriber.messages(), "t/batch").front(), "while down 0");
  EXPECT_TRUE(eventually([&] { return spool.undelivered() == 0; }, 5s));
  EXPECT_EQ(publisher.connections(), 2u);
  std::lock_guard<std::mutex> lock(notices_mutex);
  EXPECT_NE(std::find(notices.begin(), notices.end(), rice::PublisherNotice::Kind::lost), notices.end());
}

TEST(SpoolPublisher, StoppedWhileTheBrokerIsAwayItLeavesTheLinesInTheSpoolAndDoesNotHang) {
  MqttTestBroker broker;
  broker.kill();
  Spool spool;
  for (int i = 0; i < 5; ++i) spool.append("t/batch", "kept " + std::to_string(i));
  rice::SpoolPublisher publisher(settings_for(broker), *spool.spool, spool.mutex, nullptr);
  publisher.start();
  std::this_thread::sleep_for(300ms);
  const auto before = std::chrono::steady_clock::now();
  publisher.stop(2000ms);
  EXPECT_LT(std::chrono::steady_clock::now() - before, 3s);
  EXPECT_EQ(spool.undelivered(), 5u);
  EXPECT_EQ(publisher.best_effort_dropped(), 0u);
  publisher.publish_best_effort("t/kernels", "x");  // not connected: dropped and counted
  EXPECT_EQ(publisher.best_effort_dropped(), 1u);
}

TEST(SpoolPublisher, AcknowledgedLinesGoOutAgainAfterAReconnectionUntilTheWindowIsOver) {
  MqttTestBroker broker;  // no persistence: a restart forgets everything
  Spool spool;
  rice::PublisherSettings settings = settings_for(broker);
  settings.resend_window = 4000ms;
  settings.reconnect_min_ms = 1500;  // back well after the subscriber below subscribed
  rice::SpoolPublisher publisher(settings, *spool.spool, spool.mutex, nullptr);
  for (int i = 0; i < 5; ++i) spool.append("t/batch", "line " + std::to_string(i));
  publisher.start();
  ASSERT_TRUE(eventually([&] { return spool.undelivered() == 0; }, 5s));
  EXPECT_EQ(spool.kept(), 5u);  // acknowledged, kept for the window
  broker.kill();
  broker.start();
  MqttTestSubscriber subscriber(broker.port(), "t/batch");  // subscribed before the publisher is back
  spool.append("t/batch", "line 5");
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return payloads(m, "t/batch").size() >= 6; }, 10s));
  const auto got = payloads(subscriber.messages(), "t/batch");
  ASSERT_EQ(got.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(got[i], "line " + std::to_string(i));  // the window first, in order
  EXPECT_EQ(publisher.connections(), 2u);
  // 4 s after their acknowledgement on this connection, they leave the spool.
  EXPECT_TRUE(eventually([&] { return spool.kept() == 0; }, 15s)) << spool.kept() << " still kept";
  EXPECT_EQ(spool.undelivered(), 0u);
}

TEST(SpoolPublisher, WithoutAWindowALineLeavesAtItsAcknowledgement) {
  MqttTestBroker broker;
  Spool spool;
  rice::PublisherSettings settings = settings_for(broker);
  settings.resend_window = 0ms;
  rice::SpoolPublisher publisher(settings, *spool.spool, spool.mutex, nullptr);
  for (int i = 0; i < 5; ++i) spool.append("t/batch", "line " + std::to_string(i));
  publisher.start();
  ASSERT_TRUE(eventually([&] { return spool.undelivered() == 0 && spool.kept() == 0; }, 5s))
      << spool.undelivered() << " undelivered, " << spool.kept() << " kept";
}
