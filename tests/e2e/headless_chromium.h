// Debian's Chromium, headless, driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: JSON messages ended by NUL on file descriptors
// 3 and 4), so a test can load a page, wait for what it shows while the page
// stays open and live, and take a screenshot. Every wait is bounded.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>

typedef struct _JsonNode JsonNode;

namespace rice_test {

class HeadlessChromium {
 public:
  // Starts chromium with a fresh profile in a temporary folder and a window
  // of width x height CSS pixels; throws std::runtime_error when it does not
  // answer within the timeout.
  HeadlessChromium(int width, int height, std::chrono::milliseconds timeout = std::chrono::seconds(60));
  ~HeadlessChromium();  // closes the browser (killed if it does not exit) and removes the profile
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  void navigate(const std::string& url);
  // The value of a JavaScript expression, as JSON text (JSON.stringify it
  // in the expression for objects). Throws on an exception in the page.
  std::string evaluate(const std::string& expression);
  // Evaluates condition (an expression giving true/false) every 200 ms until
  // true or timeout; returns whether it became true.
  bool wait_for(const std::string& condition, std::chrono::milliseconds timeout);
  // A PNG of the page as shown (the whole page, not only the window).
  void screenshot(const std::string& png_path);
  std::string log() const;  // chromium's stderr so far

 private:
  // Sends method with params (a JSON object's text) to the page's session
  // (or the browser with session_id empty) and returns the "result" text.
  std::string call(const std::string& method, const std::string& params, bool page = true);
  std::string read_message(std::chrono::steady_clock::time_point deadline);
  void attach(int width, int height);  // to the page chromium opened, at that size

  std::string folder_;
  pid_t pid_ = -1;
  int to_browser_ = -1;
  int from_browser_ = -1;
  int next_id_ = 1;
  std::string session_id_;
  std::string pending_;  // bytes read after the last message
  std::chrono::milliseconds timeout_;
};

}  // namespace rice_test
