#include "mqtt/resend_window.h"

namespace rice {

void ResendWindow::acknowledged(uint64_t next_undelivered, Clock::time_point when) {
  if (!acknowledgements_.empty() && acknowledgements_.back().next_undelivered >= next_undelivered) return;
  acknowledgements_.push_back({next_undelivered, when});
}

uint64_t ResendWindow::keep_from(Clock::time_point now) {
  uint64_t first_kept = 0;
  while (!acknowledgements_.empty() && now - acknowledgements_.front().when >= length_) {
    first_kept = acknowledgements_.front().next_undelivered;
    acknowledgements_.pop_front();
  }
  return first_kept;
}

}  // namespace rice
