// ricepublish against a real Mosquitto broker that each test starts itself
// (tests/mqtt): every batch line of ricebatch arrives as written, with the
// run's stream id and the line's name; nothing is lost across broker kills
// (even right after the broker acknowledged lines it never saved: the resend
// window sends them again) and a pipeline restart; the spool limit drops the oldest lines and says how
// many; TLS with a test CA; a wrong password is an error naming the broker.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/rice-batch-line-event.h"
#include "gst_test_support.h"
#include "eval/json_line_reader.h"
#include "mqtt_test_broker.h"
#include "mqtt_test_subscriber.h"
#include "test_ca.h"

using namespace rice_test;
using namespace std::chrono_literals;

namespace {

std::string temporary_folder() {
  std::string templ = (std::filesystem::temp_directory_path() / "rice-publish-XXXXXX").string();
  if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp");
  return templ;
}

struct Folder {
  std::string path = temporary_folder();
  ~Folder() { std::filesystem::remove_all(path); }
};

std::vector<ReceivedMessage> on_topic(const std::vector<ReceivedMessage>& messages, const std::string& topic) {
  std::vector<ReceivedMessage> out;
  for (const auto& m : messages)
    if (m.topic == topic) out.push_back(m);
  return out;
}

// A batch line as a test writes it: batch index and a global count k, both
// known to the test, padded so that every line has the same length.
std::string synthetic_batch_line(uint64_t batch, int k) {
  char text[96];
  std::snprintf(text, sizeof text, "{\"batch\":%llu,\"k\":%05d,\"broken_pct\":12.5}", (unsigned long long)batch, k);
  return text;
}

// ricepublish alone in a harness, fed batch-line events as ricebatch sends
// them and small grey frames; its bus collects warnings and errors.
class PublishHarness {
 public:
  explicit PublishHarness(const std::string& properties) {
    harness_ = gst_harness_new_parse(("ricepublish " + properties).c_str());
    bus_ = gst_bus_new();
    gst_element_set_bus(harness_->element, bus_);
    gst_harness_set_src_caps_str(harness_, gray8_caps(32, 24).c_str());
  }
  ~PublishHarness() { close(); }
  void push_batch(uint64_t batch, const std::string& json) {
    RiceBatchLine line;
    line.batch = batch;
    line.json = json;
    ASSERT_TRUE(gst_harness_push_event(harness_, rice_batch_line_event_new(line)));
    push_frame();
  }
  void push_frame() {
    ASSERT_EQ(gst_harness_push(harness_, buffer_from_mat(cv::Mat(24, 32, CV_8UC1, cv::Scalar(90)), pts_)), GST_FLOW_OK);
    pts_ += GST_SECOND / 20;
    gst_buffer_unref(gst_harness_pull(harness_));
  }
  // Stops the element (as a pipeline going to NULL does).
  void close() {
    if (!harness_) return;
    gst_harness_teardown(harness_);
    harness_ = nullptr;
  }
  std::vector<std::string> warnings() { return texts(GST_MESSAGE_WARNING); }
  std::vector<std::string> errors() { return texts(GST_MESSAGE_ERROR); }

 private:
  std::vector<std::string> texts(GstMessageType type) {
    while (GstMessage* m = gst_bus_pop(bus_)) {
      GError* e = nullptr;
      if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_WARNING) gst_message_parse_warning(m, &e, nullptr);
      if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR) gst_message_parse_error(m, &e, nullptr);
      if (e) {
        (GST_MESSAGE_TYPE(m) == GST_MESSAGE_WARNING ? warnings_ : errors_).push_back(e->message);
        g_error_free(e);
      }
      gst_message_unref(m);
    }
    return type == GST_MESSAGE_WARNING ? warnings_ : errors_;
  }
  GstHarness* harness_ = nullptr;
  GstBus* bus_ = nullptr;
  GstClockTime pts_ = 0;
  std::vector<std::string> warnings_, errors_;
};

// The (stream_id, batch, k) of each batch message, in arrival order.
struct Delivered {
  std::string stream_id;
  uint64_t batch;
  int k;
};
std::vector<Delivered> delivered_batches(const std::vector<ReceivedMessage>& messages, const std::string& topic) {
  std::vector<Delivered> out;
  for (const auto& m : on_topic(messages, topic)) {
    const rice::JsonObject o = rice::parse_json_line(m.payload);
    out.push_back({o.at("stream_id").string, (uint64_t)rice::json_number(o, "batch"), (int)rice::json_number(o, "k")});
  }
  return out;
}

// Drops a message already seen by (stream_id, batch), as a consumer does.
std::vector<Delivered> deduplicated(const std::vector<Delivered>& all) {
  std::set<std::pair<std::string, uint64_t>> seen;
  std::vector<Delivered> out;
  for (const auto& d : all)
    if (seen.insert({d.stream_id, d.batch}).second) out.push_back(d);
  return out;
}

size_t count_unique_k(const std::vector<ReceivedMessage>& messages, const std::string& topic) {
  std::set<int> ks;
  for (const auto& d : delivered_batches(messages, topic)) ks.insert(d.k);
  return ks.size();
}

// The spool's committed position (docs/mill.md: its "committed" file starts
// with the sequence number of the first unacknowledged line).
uint64_t first_unacknowledged(const std::string& spool) {
  std::ifstream in(spool + "/committed");
  unsigned long long position = 0;
  return (in >> position) ? position : 0;
}

// Waits, at most timeout, until the broker acknowledged every spool line below `sequence`.
bool acknowledged_before(const std::string& spool, uint64_t sequence, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (first_unacknowledged(spool) < sequence) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

// A broker that saves as Mosquitto does by default, every 30 minutes (and
// when a test asks, save_now): everything it acknowledges during a test dies
// with it when it is killed, unless a subscriber already has it.
BrokerOptions saving_as_mosquitto_by_default() {
  BrokerOptions options;
  options.persistence = true;
  options.autosave_interval_seconds = 1800;
  return options;
}

// A subscriber to rice/+/batch under one persistent session that can leave
// and come back: while it is away, the broker queues QoS 1 messages for it,
// in memory until the broker's next save. Its session is saved (save_now)
// when it first subscribes, so that it survives the kills.
class Collector {
 public:
  explicit Collector(MqttTestBroker& broker) : broker_(broker) {
    join();
    if (!broker_.save_now()) throw std::runtime_error("the broker did not save the collector's session");
  }
  void leave() {
    if (!subscriber_) return;
    const auto got = subscriber_->messages();
    earlier_.insert(earlier_.end(), got.begin(), got.end());
    subscriber_.reset();  // a clean disconnect: the session stays
  }
  void join() {
    if (subscriber_) return;
    SubscriberOptions session;
    session.client_id = "test-collector";
    subscriber_ = std::make_unique<MqttTestSubscriber>(broker_.port(), "rice/+/batch", session);
  }
  std::vector<ReceivedMessage> messages() const {
    std::vector<ReceivedMessage> all = earlier_;
    if (subscriber_) {
      const auto got = subscriber_->messages();
      all.insert(all.end(), got.begin(), got.end());
    }
    return all;
  }
  bool wait_for(const std::function<bool(const std::vector<ReceivedMessage>&)>& done,
                std::chrono::milliseconds timeout) const {
    if (!subscriber_) return done(earlier_);
    return subscriber_->wait_for(
        [&](const std::vector<ReceivedMessage>& now) {
          std::vector<ReceivedMessage> all = earlier_;
          all.insert(all.end(), now.begin(), now.end());
          return done(all);
        },
        timeout);
  }

 private:
  MqttTestBroker& broker_;
  std::vector<ReceivedMessage> earlier_;
  std::unique_ptr<MqttTestSubscriber> subscriber_;
};

}  // namespace

TEST(RicePublish, EveryBatchLineOfRicebatchArrivesAsWrittenWithStreamIdAndLine) {
  MqttTestBroker broker;
  MqttTestSubscriber subscriber(broker.port(), "rice/#");
  Folder folder;
  const std::string report = folder.path + "/batches.jsonl";
  const RunResult run = run_pipeline(
      "ricesimsrc num-buffers=40 width=480 height=360 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! "
      "ricelength ! riceclassify ! ricebatch batch-grains=15 report-location=" +
      report + " ! riceoverlay ! ricepublish broker=" + broker.url() +
      " line=line-1 snapshot-seconds=0.05 kernels=true spool-location=" + folder.path + "/spool ! fakesink");
  ASSERT_EQ(run.error, "");
  std::vector<std::string> lines;
  std::ifstream in(report);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GE(lines.size(), 3u) << "the run should close several batches";
  ASSERT_TRUE(
      subscriber.wait_for([&](const auto& m) { return on_topic(m, "rice/line-1/batch").size() >= lines.size(); }, 10s));
  const auto batches = on_topic(subscriber.messages(), "rice/line-1/batch");
  ASSERT_EQ(batches.size(), lines.size());  // no duplicates on a clean run
  const rice::JsonObject first = rice::parse_json_line(batches[0].payload);
  const std::string stream_id = first.at("stream_id").string;
  EXPECT_EQ(stream_id.size(), 36u);
  for (size_t i = 0; i < lines.size(); ++i) {
    // The line of the report file, with the two fields put first.
    EXPECT_EQ(batches[i].payload, "{\"stream_id\":\"" + stream_id + "\",\"line\":\"line-1\"," + lines[i].substr(1))
        << "batch " << i;
    EXPECT_EQ(batches[i].qos, 1);
  }
  // The last batch line is the partial one closed at end of stream.
  EXPECT_NE(lines.back().find("\"partial\":true"), std::string::npos);
  // Status: online while running, offline retained once it stopped.
  EXPECT_TRUE(subscriber.wait_for(
      [](const auto& m) {
        const auto s = on_topic(m, "rice/line-1/status");
        return s.size() >= 2 && s.back().payload == "offline";
      },
      5s));
  const auto status = on_topic(subscriber.messages(), "rice/line-1/status");
  ASSERT_GE(status.size(), 2u);
  EXPECT_EQ(status.front().payload, "online");
  EXPECT_EQ(status.back().payload, "offline");
  // A snapshot: JPEG bytes (start-of-image marker).
  const auto images = on_topic(subscriber.messages(), "rice/line-1/image");
  ASSERT_FALSE(images.empty());
  EXPECT_EQ((unsigned char)images[0].payload[0], 0xFF);
  EXPECT_EQ((unsigned char)images[0].payload[1], 0xD8);
  // After riceoverlay: the annotated colour view, at the frame's size.
  const cv::Mat picture = cv::imdecode(std::vector<uint8_t>(images.back().payload.begin(), images.back().payload.end()),
                                       cv::IMREAD_UNCHANGED);
  EXPECT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.cols, 480);
  EXPECT_EQ(picture.rows, 360);
  // Per-kernel lines, with the run's identity, QoS 0.
  const auto kernels = on_topic(subscriber.messages(), "rice/line-1/kernels");
  ASSERT_FALSE(kernels.empty());
  EXPECT_EQ(kernels[0].qos, 0);
  const rice::JsonObject k = rice::parse_json_line(kernels[0].payload);
  EXPECT_EQ(k.at("stream_id").string, stream_id);
  EXPECT_TRUE(k.count("status"));
  // No health object in these batch lines yet: nothing on .../health.
  EXPECT_TRUE(on_topic(subscriber.messages(), "rice/line-1/health").empty());

  // A new subscriber gets the retained status and image at once.
  MqttTestSubscriber late(broker.port(), "rice/#");
  ASSERT_TRUE(late.wait_for([](const auto& m) { return m.size() >= 2; }, 5s));
  for (const auto& m : late.messages()) {
    EXPECT_TRUE(m.retained) << m.topic;
    if (m.topic == "rice/line-1/status") {
      EXPECT_EQ(m.payload, "offline");
    }
  }
}

TEST(RicePublish, FiveHundredBatchesThroughThreeBrokerKillsAndAPipelineRestartAllArriveInOrderOnce) {
  MqttTestBroker broker(saving_as_mosquitto_by_default());
  Collector collector(broker);
  Folder folder;
  const std::string spool = folder.path + "/spool";
  // resend-seconds left at its default (an hour): the window covers the whole test.
  const std::string properties = "broker=" + broker.url() + " line=l1 snapshot-seconds=0 spool-location=" + spool;
  const std::string topic = "rice/l1/batch";
  int k = 0;
  {
    PublishHarness run1(properties);
    for (uint64_t batch = 0; batch < 420; ++batch, ++k) {
      if (batch == 130 || batch == 380) collector.leave();  // its session queues what comes, in memory only
      // Killed right after the broker acknowledged every line so far (the
      // spool's committed position, line = batch here): what it queued for
      // the absent collector is lost; only ricepublish's window has it.
      if (batch == 150 || batch == 400) {
        ASSERT_TRUE(acknowledged_before(spool, batch, 10s)) << "batch " << batch;
        broker.kill();
      }
      if (batch == 300) broker.kill();  // with the collector there: whatever was in flight
      if (batch == 190 || batch == 340) {
        broker.start();
        collector.join();
      }
      run1.push_batch(batch, synthetic_batch_line(batch, k));
      std::this_thread::sleep_for(10ms);  // 40 batches = 0.4 s of outage each time, plus the restart
    }
    run1.close();  // the broker is down: the spool keeps the window and what was never acknowledged
  }
  broker.start();
  collector.join();
  {
    PublishHarness run2(properties);  // a new run: its batches count from 0 again, under a new stream id
    for (uint64_t batch = 0; batch < 80; ++batch, ++k) {
      run2.push_batch(batch, synthetic_batch_line(batch, k));
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_TRUE(collector.wait_for([&](const auto& m) { return count_unique_k(m, topic) >= 500; }, 60s))
        << count_unique_k(collector.messages(), topic) << " of 500 arrived";
    EXPECT_TRUE(run2.errors().empty());
  }
  const auto all = delivered_batches(collector.messages(), topic);
  const auto once = deduplicated(all);
  ASSERT_EQ(once.size(), 500u) << all.size() << " messages in all";
  // In order: k is the order the test made them in.
  for (int i = 0; i < 500; ++i) ASSERT_EQ(once[i].k, i) << "position " << i;
  // Two runs: 420 batches of the first stream, then 80 of the second, each from 0.
  EXPECT_EQ(once[0].stream_id, once[419].stream_id);
  EXPECT_NE(once[419].stream_id, once[420].stream_id);
  EXPECT_EQ(once[420].batch, 0u);
  EXPECT_EQ(once[499].batch, 79u);
  std::cout << "[ figures ] " << all.size() << " batch messages for 500 batches (" << all.size() - 500
            << " duplicates dropped by (stream_id, batch))\n";
}

TEST(RicePublish, WithoutAResendWindowABrokerKilledAfterItsAcknowledgementsLosesThem) {
  // The control for the test above: the same kill with resend-seconds=0
  // (ricepublish trims a line at its acknowledgement, as before the window)
  // loses exactly the lines the broker acknowledged and had not passed on.
  MqttTestBroker broker(saving_as_mosquitto_by_default());
  Collector collector(broker);
  Folder folder;
  const std::string spool = folder.path + "/spool";
  const std::string topic = "rice/l8/batch";
  PublishHarness run("broker=" + broker.url() + " line=l8 snapshot-seconds=0 resend-seconds=0 spool-location=" + spool);
  for (int k = 0; k < 10; ++k) run.push_batch(k, synthetic_batch_line(k, k));
  ASSERT_TRUE(collector.wait_for([&](const auto& m) { return count_unique_k(m, topic) >= 10; }, 10s));
  collector.leave();
  for (int k = 10; k < 30; ++k) run.push_batch(k, synthetic_batch_line(k, k));
  ASSERT_TRUE(acknowledged_before(spool, 30, 10s));
  broker.kill();
  broker.start();
  collector.join();
  for (int k = 30; k < 40; ++k) run.push_batch(k, synthetic_batch_line(k, k));
  // Lines go out in order, so once 39 is there, anything sent again before it is too.
  ASSERT_TRUE(collector.wait_for(
      [&](const auto& m) {
        for (const auto& d : delivered_batches(m, topic))
          if (d.k == 39) return true;
        return false;
      },
      20s));
  std::set<int> arrived;
  for (const auto& d : delivered_batches(collector.messages(), topic)) arrived.insert(d.k);
  for (int k = 0; k < 40; ++k) EXPECT_EQ(arrived.count(k), (k >= 10 && k < 30) ? 0u : 1u) << "batch " << k;
}

TEST(RicePublish, ASpoolOverItsLimitDropsTheOldestLinesAndTheWarningsSayHowMany) {
  MqttTestBroker broker;
  broker.kill();  // nothing listens on its port until it starts again
  Folder folder;
  const std::string url = broker.url();
  const std::string topic = "rice/l2/batch";
  const double limit_mb = 0.01;  // 10,485 bytes
  size_t dropped_in_warnings = 0;
  {
    PublishHarness run("broker=" + url + " line=l2 snapshot-seconds=0 spool-max-mb=0.01 spool-location=" + folder.path +
                       "/spool");
    for (int k = 0; k < 200; ++k) run.push_batch(k, synthetic_batch_line(k, k));
    for (const std::string& w : run.warnings()) {
      size_t n = 0;
      if (std::sscanf(w.c_str(), "The spool is over spool-max-mb=%*g: dropped the %zu oldest", &n) == 1)
        dropped_in_warnings += n;
    }
    EXPECT_TRUE(run.errors().empty());
  }
  // The spool's records are "<sequence> <topic>\t<payload>\n"; the payload is
  // the line with {"stream_id":"<36>","line":"l2", before it. Counted from the
  // newest back, those that fit in the limit are kept.
  const size_t payload_extra = std::string("{\"stream_id\":\"\",\"line\":\"l2\",").size() + 36 - 1;
  size_t kept = 0, bytes = 0;
  for (int k = 199; k >= 0; --k) {
    const size_t record =
        std::to_string(k).size() + 1 + topic.size() + 1 + synthetic_batch_line(k, k).size() + payload_extra + 1;
    if (bytes + record > (size_t)(limit_mb * 1024 * 1024)) break;
    bytes += record;
    ++kept;
  }
  ASSERT_GT(kept, 50u);
  ASSERT_LT(kept, 200u);
  EXPECT_EQ(dropped_in_warnings, 200u - kept);
  // Once the broker is back, a new run sends exactly the newest lines, in order.
  broker.start();
  MqttTestSubscriber subscriber(broker.port(), "rice/#");
  PublishHarness next("broker=" + url + " line=l2 snapshot-seconds=0 spool-location=" + folder.path + "/spool");
  next.push_frame();
  ASSERT_TRUE(subscriber.wait_for([&](const auto& m) { return on_topic(m, topic).size() >= kept; }, 10s));
  const auto arrived = delivered_batches(subscriber.messages(), topic);
  ASSERT_EQ(arrived.size(), kept);
  for (size_t i = 0; i < kept; ++i) EXPECT_EQ(arrived[i].k, (int)(200 - kept + i));
}

TEST(RicePublish, AWrongPasswordIsAnElementErrorNamingTheBrokerNotAHang) {
  BrokerOptions options;
  options.user = "line-1";
  options.password = "right-one";
  MqttTestBroker broker(options);
  Folder folder;
  const std::string credentials = folder.path + "/credentials";
  {
    std::ofstream f(credentials);
    f << "user=line-1\npassword=wrong-one\n";
  }
  chmod(credentials.c_str(), 0600);
  const auto started = std::chrono::steady_clock::now();
  const RunResult run = run_pipeline(
      "videotestsrc is-live=true num-buffers=600 ! video/x-raw,format=GRAY8,"
      "width=64,height=48 ! ricepublish broker=" +
          broker.url() + " line=l3 credentials-file=" + credentials + " spool-location=" + folder.path +
          "/spool ! fakesink",
      nullptr, 30 * GST_SECOND);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "[ message ] " << run.error << "\n";
  EXPECT_NE(run.error.find("refused"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find(broker.url()), std::string::npos) << run.error;
  EXPECT_EQ(run.error.find("wrong-one"), std::string::npos) << "the password must not be in the message";
  EXPECT_LT(seconds, 20.0) << "600 frames at 30 fps take 20 s: the error must come first";
}

TEST(RicePublish, SpeaksTlsWithTheTestCaAndRefusesABrokerSignedByAnother) {
  Folder folder;
  Folder other_folder;
  const TestCa ca = make_test_ca(folder.path);
  const TestCa other = make_test_ca(other_folder.path, "another CA");
  BrokerOptions options;
  options.ca_file = ca.ca_file;
  options.cert_file = ca.cert_file;
  options.key_file = ca.key_file;
  MqttTestBroker broker(options);
  SubscriberOptions tls;
  tls.ca_file = ca.ca_file;
  MqttTestSubscriber subscriber(broker.port(), "rice/#", tls);
  {
    PublishHarness run("broker=" + broker.url() + " line=l4 snapshot-seconds=0 ca-file=" + ca.ca_file +
                       " spool-location=" + folder.path + "/spool");
    for (int k = 0; k < 5; ++k) run.push_batch(k, synthetic_batch_line(k, k));
    EXPECT_TRUE(subscriber.wait_for([](const auto& m) { return on_topic(m, "rice/l4/batch").size() >= 5; }, 10s));
    EXPECT_TRUE(run.errors().empty());
  }
  // Trusting another CA: an error that names the broker and the certificate, nothing published.
  PublishHarness untrusted("broker=" + broker.url() + " line=l5 snapshot-seconds=0 ca-file=" + other.ca_file +
                           " spool-location=" + folder.path + "/spool5");
  untrusted.push_batch(0, synthetic_batch_line(0, 0));
  std::vector<std::string> errors;
  for (int i = 0; i < 100 && errors.empty(); ++i) {
    std::this_thread::sleep_for(100ms);
    errors = untrusted.errors();
  }
  ASSERT_EQ(errors.size(), 1u);
  std::cout << "[ message ] " << errors[0] << "\n";
  EXPECT_NE(errors[0].find(broker.url()), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("not trusted"), std::string::npos) << errors[0];
  EXPECT_TRUE(on_topic(subscriber.messages(), "rice/l5/batch").empty());
}

TEST(RicePublish, TheHealthObjectOfABatchLineGoesToItsOwnTopic) {
  MqttTestBroker broker;
  MqttTestSubscriber subscriber(broker.port(), "rice/#");
  Folder folder;
  PublishHarness run("broker=" + broker.url() + " line=l6 snapshot-seconds=0 spool-location=" + folder.path);
  run.push_batch(0, R"({"batch":0,"broken_pct":10})");
  run.push_batch(1, R"({"batch":1,"health":{"background":{"level":31.5},"codes":["light_drift"]},"x":1})");
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return on_topic(m, "rice/l6/batch").size() >= 2; }, 10s));
  ASSERT_TRUE(subscriber.wait_for([](const auto& m) { return !on_topic(m, "rice/l6/health").empty(); }, 5s));
  const auto health = on_topic(subscriber.messages(), "rice/l6/health");
  ASSERT_EQ(health.size(), 1u);  // batch 0 had none
  const std::string stream_id =
      rice::parse_json_line(on_topic(subscriber.messages(), "rice/l6/batch")[0].payload).at("stream_id").string;
  EXPECT_EQ(health[0].payload, "{\"stream_id\":\"" + stream_id +
                                   "\",\"line\":\"l6\",\"batch\":1,\"background\":{\"level\":31.5},\"codes\":["
                                   "\"light_drift\"]}");
}

TEST(RicePublish, ALineNameThatIsNotOneTopicLevelIsRefused) {
  GstElement* e = gst_element_factory_make("ricepublish", nullptr);
  ASSERT_NE(e, nullptr);
  g_object_set(e, "line", "line-7", nullptr);
  g_object_set(e, "line", "a/b", nullptr);
  g_object_set(e, "line", "a+", nullptr);
  gchar* line = nullptr;
  g_object_get(e, "line", &line, nullptr);
  EXPECT_STREQ(line, "line-7");
  g_free(line);
  gst_object_unref(e);
}

TEST(RicePublish, TheResendWindowCoversMosquittosDefaultAutosaveIntervalTwice) {
  GstElement* e = gst_element_factory_make("ricepublish", nullptr);
  ASSERT_NE(e, nullptr);
  gdouble seconds = 0;
  g_object_get(e, "resend-seconds", &seconds, nullptr);
  EXPECT_DOUBLE_EQ(seconds, 2 * 1800.0);  // mosquitto.conf(5): autosave_interval defaults to 1800 s
  gst_object_unref(e);
}
