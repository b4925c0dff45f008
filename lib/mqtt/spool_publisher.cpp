#include "mqtt/spool_publisher.h"

#include <fcntl.h>
#include <mosquitto.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rice {

namespace {

using Clock = std::chrono::steady_clock;

void init_library_once() {
  static std::once_flag once;
  std::call_once(once, [] { mosquitto_lib_init(); });
}

// Whether a TCP connection to host:port opens within timeout_ms. Probed
// before mosquitto_connect, which blocks for as long as the system's TCP
// connect does (minutes to a host that does not answer); this bounds the
// wait, so a stop never hangs on an unreachable broker. "" when it opens,
// else the reason.
std::string tcp_probe(const std::string& host, int port, int timeout_ms) {
  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int gai = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (gai != 0) return std::string("cannot resolve the host name: ") + gai_strerror(gai);
  std::string reason = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    int err = 0;
    if (connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      err = errno;
      if (err == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        const int n = poll(&p, 1, timeout_ms);
        socklen_t len = sizeof err;
        if (n == 1)
          getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
        else
          err = ETIMEDOUT;
      }
    }
    close(fd);
    if (err == 0) {
      freeaddrinfo(found);
      return "";
    }
    reason = std::strerror(err);
  }
  freeaddrinfo(found);
  return reason;
}

}  // namespace

std::string spool_entry(const std::string& topic, const std::string& payload) { return topic + "\t" + payload; }

SpoolPublisher::SpoolPublisher(PublisherSettings settings, LineSpool& spool, std::mutex& spool_mutex, Listener listener)
    : settings_(std::move(settings)),
      broker_name_(to_string(settings_.broker)),
      spool_(spool),
      spool_mutex_(spool_mutex),
      listener_(std::move(listener)),
      window_(settings_.resend_window) {
  init_library_once();
  backoff_ms_ = settings_.reconnect_min_ms;
}

SpoolPublisher::~SpoolPublisher() { stop(); }

void SpoolPublisher::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] { run(); });
}

void SpoolPublisher::publish_latest(const std::string& topic, std::string payload) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_topic_ = topic;
  latest_payload_ = std::move(payload);
  latest_pending_ = true;
}

void SpoolPublisher::publish_best_effort(const std::string& topic, std::string payload) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!connected_ || best_effort_.size() >= settings_.best_effort_queue_max) {
    ++best_effort_dropped_;
    return;
  }
  best_effort_.emplace_back(topic, std::move(payload));
}

void SpoolPublisher::stop(std::chrono::milliseconds drain_timeout) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopping_) drain_deadline_ = Clock::now() + drain_timeout;
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool SpoolPublisher::connected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return connected_;
}

uint64_t SpoolPublisher::best_effort_dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return best_effort_dropped_;
}

uint64_t SpoolPublisher::connections() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return connections_;
}

void SpoolPublisher::notify(PublisherNotice::Kind kind, const std::string& message) {
  if (listener_) listener_(PublisherNotice{kind, message});
}

void SpoolPublisher::on_connect(struct mosquitto*, void* self_ptr, int rc, int flags) {
  auto* self = static_cast<SpoolPublisher*>(self_ptr);
  if (rc == 0) {
    self->connack_ = true;
    self->session_present_ = (flags & 1) != 0;
  } else if (rc == 3) {  // "server unavailable": the broker is not ready yet, try again later
    self->dropped_ = true;
  } else {  // a wrong protocol, client id, user name or password, or no right to connect: final
    self->refused_ = true;
    self->refusal_code_ = rc;
  }
}

void SpoolPublisher::on_disconnect(struct mosquitto*, void* self_ptr, int) {
  static_cast<SpoolPublisher*>(self_ptr)->dropped_ = true;
}

void SpoolPublisher::on_publish(struct mosquitto*, void* self_ptr, int mid) {
  auto* self = static_cast<SpoolPublisher*>(self_ptr);
  if (mid == self->offline_mid_) self->offline_acked_ = true;
  for (InFlight& f : self->in_flight_)
    if (f.mid == mid) f.acked = true;
  self->advance();
}

void SpoolPublisher::advance() {
  // The spool advances over the acknowledged lines at its head only, so that
  // a line is never marked delivered before an older one.
  size_t done = 0;
  while (done < in_flight_.size() && in_flight_[done].acked) ++done;
  if (done == 0) return;
  const uint64_t next = in_flight_[done - 1].sequence + 1;
  in_flight_.erase(in_flight_.begin(), in_flight_.begin() + static_cast<long>(done));
  window_.acknowledged(next, Clock::now());
  try {
    std::lock_guard<std::mutex> lock(spool_mutex_);
    spool_.commit(next);  // ignored for kept lines sent again: they were committed before
  } catch (const std::exception& e) {
    // The lines were delivered; they may be sent again after a restart.
    if (!spool_error_reported_)
      notify(PublisherNotice::Kind::spool_failed, std::string("Cannot record delivered lines: ") + e.what());
    spool_error_reported_ = true;
  }
}

void SpoolPublisher::trim_window() {
  const uint64_t keep_from = window_.keep_from(Clock::now());
  if (keep_from == 0) return;
  try {
    std::lock_guard<std::mutex> lock(spool_mutex_);
    spool_.release(keep_from);
  } catch (const std::exception& e) {
    if (!spool_error_reported_)
      notify(PublisherNotice::Kind::spool_failed, std::string("Cannot release acknowledged lines: ") + e.what());
    spool_error_reported_ = true;
  }
}

void SpoolPublisher::on_log(struct mosquitto*, void* self_ptr, int, const char* text) {
  if (text && std::strstr(text, "OpenSSL Error")) static_cast<SpoolPublisher*>(self_ptr)->last_tls_error_ = text;
}

bool SpoolPublisher::open_connection() {
  const std::string unreachable = tcp_probe(settings_.broker.host, settings_.broker.port, settings_.connect_timeout_ms);
  if (!unreachable.empty()) {
    if (!outage_reported_)
      notify(PublisherNotice::Kind::unreachable, "Cannot reach the broker " + broker_name_ + ": " + unreachable);
    outage_reported_ = true;
    return false;
  }
  client_ = mosquitto_new(settings_.client_id.c_str(), true, this);
  if (!client_) {
    notify(PublisherNotice::Kind::unreachable, "Could not make an MQTT client for " + broker_name_);
    return false;
  }
  mosquitto_connect_with_flags_callback_set(client_, on_connect);
  mosquitto_disconnect_callback_set(client_, on_disconnect);
  mosquitto_publish_callback_set(client_, on_publish);
  mosquitto_log_callback_set(client_, on_log);
  mosquitto_max_inflight_messages_set(client_, static_cast<unsigned>(settings_.in_flight_max + 2));
  const char offline[] = "offline";
  mosquitto_will_set(client_, settings_.status_topic.c_str(), sizeof offline - 1, offline, 1, true);
  if (!settings_.user.empty()) mosquitto_username_pw_set(client_, settings_.user.c_str(), settings_.password.c_str());
  if (settings_.broker.tls) {
    const char* ca = settings_.ca_file.empty() ? nullptr : settings_.ca_file.c_str();
    if (!ca) mosquitto_int_option(client_, MOSQ_OPT_TLS_USE_OS_CERTS, 1);
    const int rc = mosquitto_tls_set(client_, ca, ca ? nullptr : "/etc/ssl/certs",
                                     settings_.cert_file.empty() ? nullptr : settings_.cert_file.c_str(),
                                     settings_.key_file.empty() ? nullptr : settings_.key_file.c_str(), nullptr);
    if (rc != MOSQ_ERR_SUCCESS) {
      given_up_ = true;
      notify(PublisherNotice::Kind::tls_failed, "TLS settings for " + broker_name_ +
                                                    " refused: " + mosquitto_strerror(rc) +
                                                    " (check ca-file, cert-file and key-file)");
      close_connection();
      return false;
    }
  }
  connack_ = refused_ = dropped_ = session_present_ = false;
  last_tls_error_.clear();
  const int rc =
      mosquitto_connect(client_, settings_.broker.host.c_str(), settings_.broker.port, settings_.keepalive_seconds);
  if (rc != MOSQ_ERR_SUCCESS) {
    report_failed_attempt(rc);
    close_connection();
    return false;
  }
  connect_started_ = Clock::now();
  return true;
}

void SpoolPublisher::report_failed_attempt(int rc) {
  // OpenSSL's reason comes through libmosquitto's log.
  if (last_tls_error_.find("certificate verify failed") != std::string::npos) {
    given_up_ = true;
    notify(PublisherNotice::Kind::tls_failed, "TLS with " + broker_name_ +
                                                  " failed: the broker's certificate is not trusted (" +
                                                  last_tls_error_ + "); set ca-file to the CA that signed it");
  } else if (!outage_reported_) {
    notify(PublisherNotice::Kind::unreachable,
           "Cannot connect to the broker " + broker_name_ + ": " +
               (rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc)) +
               (last_tls_error_.empty() ? "" : " (" + last_tls_error_ + ")"));
    outage_reported_ = true;
  }
}

void SpoolPublisher::close_connection() {
  if (client_) mosquitto_destroy(client_);
  client_ = nullptr;
  connack_ = false;
  in_flight_.clear();  // a new connection sends them again
  offline_mid_ = -1;
  std::lock_guard<std::mutex> lock(mutex_);
  connected_ = false;
  best_effort_.clear();
}

void SpoolPublisher::wait_backoff() {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, std::chrono::milliseconds(backoff_ms_), [this] { return stopping_; });
  backoff_ms_ = std::min(backoff_ms_ * 2, settings_.reconnect_max_ms);
}

bool SpoolPublisher::drained() {
  std::lock_guard<std::mutex> lock(spool_mutex_);
  return in_flight_.empty() && spool_.undelivered_lines() == 0;
}

void SpoolPublisher::pump() {
  // Spool lines, in order, up to the in-flight limit.
  if (in_flight_.size() < settings_.in_flight_max) {
    std::vector<SpoolLine> lines;
    try {
      std::lock_guard<std::mutex> lock(spool_mutex_);
      next_to_send_ = std::max(next_to_send_, spool_.first_kept());
      lines = spool_.read(next_to_send_, settings_.in_flight_max - in_flight_.size());
    } catch (const std::exception& e) {
      if (!spool_error_reported_)
        notify(PublisherNotice::Kind::spool_failed, std::string("Cannot read the spool: ") + e.what());
      spool_error_reported_ = true;
    }
    for (const SpoolLine& line : lines) {
      const size_t tab = line.text.find('\t');
      next_to_send_ = line.sequence + 1;
      if (tab == std::string::npos) {  // not ours: skip it, marked delivered with the next acknowledgement
        in_flight_.push_back({line.sequence, -1, true});
        continue;
      }
      const std::string topic = line.text.substr(0, tab);
      int mid = 0;
      const int rc = mosquitto_publish(client_, &mid, topic.c_str(), static_cast<int>(line.text.size() - tab - 1),
                                       line.text.data() + tab + 1, 1, false);
      if (rc != MOSQ_ERR_SUCCESS) {
        dropped_ = true;
        return;
      }
      in_flight_.push_back({line.sequence, mid, false});
    }
    advance();  // lines that were not ours
  }
  std::string latest_topic, latest_payload;
  std::vector<std::pair<std::string, std::string>> best_effort;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (latest_pending_) {
      latest_topic.swap(latest_topic_);
      latest_payload.swap(latest_payload_);
      latest_pending_ = false;
    }
    best_effort.swap(best_effort_);
  }
  if (!latest_topic.empty())
    mosquitto_publish(client_, nullptr, latest_topic.c_str(), static_cast<int>(latest_payload.size()),
                      latest_payload.data(), 0, true);
  for (const auto& [topic, payload] : best_effort)
    mosquitto_publish(client_, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 0, false);
}

void SpoolPublisher::run() {
  for (;;) {
    bool stopping;
    Clock::time_point deadline;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping = stopping_;
      deadline = drain_deadline_;
    }
    if (!client_) {
      if (stopping || given_up_) break;
      if (!open_connection()) {
        if (given_up_) break;
        wait_backoff();
        continue;
      }
    }
    int rc = mosquitto_loop(client_, 50, 1);
    if (refused_) {
      given_up_ = true;
      notify(PublisherNotice::Kind::refused,
             "The broker " + broker_name_ + " refused the connection: " + mosquitto_connack_string(refusal_code_) +
                 (settings_.user.empty() ? " (no credentials-file set)" : " (check credentials-file)"));
      close_connection();
      break;
    }
    if (rc != MOSQ_ERR_SUCCESS || dropped_ ||
        (!connack_ && Clock::now() - connect_started_ > std::chrono::milliseconds(settings_.connect_timeout_ms))) {
      const bool was_connected = connack_;
      if (!was_connected) {
        report_failed_attempt(rc);
      } else if (!outage_reported_) {
        notify(PublisherNotice::Kind::lost,
               "Lost the connection to the broker " + broker_name_ + "; spooling and reconnecting");
        outage_reported_ = true;
      }
      close_connection();
      if (stopping || given_up_) break;
      wait_backoff();
      continue;
    }
    if (!connack_) continue;
    bool just_connected = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!connected_) {
        connected_ = true;
        ++connections_;
        just_connected = true;
      }
    }
    if (just_connected) {
      backoff_ms_ = settings_.reconnect_min_ms;
      outage_reported_ = false;
      // From the first kept line: whether this broker still has what an
      // earlier connection had acknowledged, nothing in CONNACK says (a
      // broker restored from an older save reports a session as well).
      next_to_send_ = 0;
      window_.new_connection();
      size_t kept = 0;
      {
        std::lock_guard<std::mutex> lock(spool_mutex_);
        kept = spool_.kept_lines();
      }
      const char online[] = "online";
      mosquitto_publish(client_, nullptr, settings_.status_topic.c_str(), sizeof online - 1, online, 1, true);
      notify(PublisherNotice::Kind::connected,
             "Connected to the broker " + broker_name_ + " (session present: " + (session_present_ ? "yes" : "no") +
                 "); sending again " + std::to_string(kept) + " acknowledged lines of the resend window");
    }
    if (stopping && offline_mid_ < 0 && (drained() || Clock::now() >= deadline)) {
      const char offline[] = "offline";
      mosquitto_publish(client_, &offline_mid_, settings_.status_topic.c_str(), sizeof offline - 1, offline, 1, true);
      // Bounded wait for its acknowledgement, then a clean disconnect (no last will).
      const auto until = Clock::now() + std::chrono::seconds(2);
      while (!offline_acked_ && !dropped_ && Clock::now() < until && mosquitto_loop(client_, 50, 1) == 0) {
      }
      mosquitto_disconnect(client_);
      mosquitto_loop(client_, 50, 1);
      close_connection();
      break;
    }
    if (offline_mid_ < 0) {
      pump();
      trim_window();
    }
  }
  close_connection();
}

}  // namespace rice
