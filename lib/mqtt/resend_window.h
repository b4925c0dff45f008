// Which acknowledged spool lines ricepublish still keeps to send again. A
// broker acknowledges a QoS 1 message when it has it in memory, and saves it
// to disk only at its next autosave (Mosquitto: autosave_interval, 1800 s by
// default); killed before that, it loses the message. So a line stays in the
// spool (LineSpool's kept lines) until it was acknowledged at least `length`
// ago on the connection that is up now, and every new connection sends the
// kept lines again, in order, before new ones; they are acknowledged again
// on it and their time starts anew. An acknowledgement heard on an earlier
// connection counts for nothing: the broker it came from may have died since.
// Framework-free; the clock is passed in. docs/mill.md, "Nothing lost".
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>

namespace rice {

// How long a line is kept after the broker's acknowledgement by default: an
// hour, twice Mosquitto's default autosave_interval (1800 s), so that a line
// acknowledged just after a save is kept past the next one with room for a
// slow save. At one batch line a minute that is 60 lines of about 2 kB.
constexpr std::chrono::seconds kDefaultResendWindow{3600};

class ResendWindow {
 public:
  using Clock = std::chrono::steady_clock;
  // length 0: nothing is kept once acknowledged.
  explicit ResendWindow(std::chrono::milliseconds length) : length_(length) {}

  // A new connection: the acknowledgements heard so far no longer count.
  void new_connection() { acknowledgements_.clear(); }
  // Every line below next_undelivered was acknowledged, at `when`, on the
  // current connection (which sent them in order, from the first kept line).
  void acknowledged(uint64_t next_undelivered, Clock::time_point when);
  // The first line to keep at `now`: every line below it was acknowledged on
  // the current connection at least `length` before now. 0 when none was.
  uint64_t keep_from(Clock::time_point now);

  std::chrono::milliseconds length() const { return length_; }

 private:
  struct Acknowledgement {
    uint64_t next_undelivered;
    Clock::time_point when;
  };
  std::chrono::milliseconds length_;
  std::deque<Acknowledgement> acknowledgements_;  // on the current connection, oldest first
};

}  // namespace rice
