// Publishes the lines of a LineSpool to an MQTT broker in order, with QoS 1,
// and marks each delivered only when the broker acknowledged it (PUBACK), so
// that nothing is lost while the broker is away: the caller appends to the
// spool, never waits for the network. One thread of its own runs the
// libmosquitto client (mosquitto_loop), connects with a bounded wait,
// reconnects with doubling backoff, and on each new connection sends again
// the acknowledged lines still in the resend window (resend_window.h: a
// broker killed before its next save loses what it acknowledged), then every
// unacknowledged line, in order (a consumer drops what it already has).
// Besides the spool it carries a retained status ("online" on connect,
// "offline" on stop and as the broker-side last will), the newest of a
// retained "latest" message (the snapshot image), and best-effort QoS 0
// lines that are dropped, and counted, while there is no connection.
// Framework-free: libmosquitto only. docs/mill.md.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/broker_address.h"
#include "io/line_spool.h"
#include "mqtt/resend_window.h"

struct mosquitto;

namespace rice {

struct PublisherSettings {
  BrokerAddress broker;
  std::string client_id;            // unique per publisher (the broker drops a second client of the same id)
  std::string user, password;       // empty user: anonymous
  std::string ca_file;              // TLS: the CA that signed the broker's certificate (empty: the system's CAs)
  std::string cert_file, key_file;  // TLS client certificate, both or neither
  std::string status_topic;         // retained "online" / "offline"
  int keepalive_seconds = 30;
  int connect_timeout_ms = 5000;  // TCP connect, then again for the broker's CONNACK
  int reconnect_min_ms = 500;     // backoff after a failed or lost connection, doubling up to
  int reconnect_max_ms = 30000;
  size_t in_flight_max = 32;  // spool lines sent and not yet acknowledged
  // Acknowledged lines stay in the spool this long on a connection, and are
  // sent again on the next one (0: trimmed at the acknowledgement).
  std::chrono::milliseconds resend_window = kDefaultResendWindow;
  size_t best_effort_queue_max = 20000;
};

// What the caller hears about: a refusal (wrong credentials) and an untrusted
// certificate are final, the publisher stops trying; a spool that cannot be
// read or updated is reported once; the rest are states.
struct PublisherNotice {
  enum class Kind { connected, unreachable, lost, refused, tls_failed, spool_failed } kind;
  std::string message;  // names the broker, never the password
};

// A spool line is the topic, a tab, and the payload.
std::string spool_entry(const std::string& topic, const std::string& payload);

class SpoolPublisher {
 public:
  using Listener = std::function<void(const PublisherNotice&)>;
  // The spool and its mutex (held around every use of the spool, by the
  // caller too) outlive the publisher. The listener is called from the
  // publisher's thread.
  SpoolPublisher(PublisherSettings settings, LineSpool& spool, std::mutex& spool_mutex, Listener listener);
  ~SpoolPublisher();  // stop() without waiting
  SpoolPublisher(const SpoolPublisher&) = delete;
  SpoolPublisher& operator=(const SpoolPublisher&) = delete;

  void start();
  // The newest payload for a retained topic (QoS 0); an older one not yet sent is replaced.
  void publish_latest(const std::string& topic, std::string payload);
  // QoS 0, not spooled: dropped while there is no connection or the queue is full.
  void publish_best_effort(const std::string& topic, std::string payload);
  // Waits up to drain_timeout for what is spooled to be acknowledged, then
  // publishes "offline", disconnects and joins. Whatever is left stays in the
  // spool for the next run.
  void stop(std::chrono::milliseconds drain_timeout = std::chrono::milliseconds(0));

  bool connected() const;
  uint64_t best_effort_dropped() const;
  uint64_t connections() const;  // successful CONNACKs so far

 private:
  struct InFlight {
    uint64_t sequence;
    int mid;
    bool acked;
  };
  void run();
  bool open_connection();
  void close_connection();
  void report_failed_attempt(int rc);
  void pump();
  void advance();
  void trim_window();
  void wait_backoff();
  bool drained();
  void notify(PublisherNotice::Kind kind, const std::string& message);
  static void on_connect(struct mosquitto*, void* self, int rc, int flags);
  static void on_disconnect(struct mosquitto*, void* self, int rc);
  static void on_publish(struct mosquitto*, void* self, int mid);
  static void on_log(struct mosquitto*, void* self, int level, const char* text);

  const PublisherSettings settings_;
  const std::string broker_name_;
  LineSpool& spool_;
  std::mutex& spool_mutex_;
  Listener listener_;

  // The connection: touched only by the publisher's thread.
  struct mosquitto* client_ = nullptr;
  bool connack_ = false, refused_ = false, dropped_ = false, given_up_ = false;
  bool session_present_ = false;  // CONNACK's flag; always false with the clean session we ask for
  int refusal_code_ = 0;
  std::string last_tls_error_;
  std::chrono::steady_clock::time_point connect_started_;
  std::vector<InFlight> in_flight_;
  ResendWindow window_;
  uint64_t next_to_send_ = 0;
  int backoff_ms_ = 0;
  bool outage_reported_ = false;
  bool spool_error_reported_ = false;
  int offline_mid_ = -1;
  bool offline_acked_ = false;

  // Shared with the caller's threads.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::chrono::steady_clock::time_point drain_deadline_;
  std::string latest_topic_, latest_payload_;
  bool latest_pending_ = false;
  std::vector<std::pair<std::string, std::string>> best_effort_;
  uint64_t best_effort_dropped_ = 0, connections_ = 0;
  bool connected_ = false;
  std::thread thread_;
};

}  // namespace rice
