/* The report writer of ricebatch: appends whole lines to report files on a
 * thread of its own, so that a slow or stalled disk never holds up the
 * streaming thread (a live camera would drop frames; docs/performance.md,
 * "Report files"). A job's lines are written and flushed before its message,
 * if any, is posted on the element's bus. The queue is bounded: a disk slower
 * than the stream for long holds the streaming thread back rather than
 * losing lines. A write that fails is an element error naming the file (the
 * file is cut back to its last whole line by rice::LineFile); nothing is
 * written after it. */
#pragma once

#include <gst/gst.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/line_file.h"

class RiceReportWriter {
 public:
  // Up to this many pending jobs: about 3 minutes of frames at 20 fps.
  static constexpr size_t kMaxJobs = 4096;

  // Errors and messages go to element's bus.
  explicit RiceReportWriter(GstElement* element);
  // Writes what is queued, then joins the thread.
  ~RiceReportWriter();
  RiceReportWriter(const RiceReportWriter&) = delete;
  RiceReportWriter& operator=(const RiceReportWriter&) = delete;

  // Queues lines for file (which may be null: message only) and takes message
  // (may be null), posted once the lines are written. what names the lines
  // in an error ("batch report line"). Waits while the queue is full.
  void write(rice::LineFile* file, std::vector<std::string> lines, const char* what, GstMessage* message = nullptr);
  // Waits until every job queued so far is written and its message posted.
  void drain();
  // A write failed (its element error is on the bus).
  bool failed() const { return failed_.load(); }

 private:
  struct Job {
    rice::LineFile* file = nullptr;
    const char* what = "";
    std::vector<std::string> lines;
    GstMessage* message = nullptr;
  };
  void run();
  void write_job(Job& job);

  GstElement* element_;
  std::mutex mutex_;
  std::condition_variable wake_, space_, idle_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  bool busy_ = false;
  std::atomic<bool> failed_{false};
  std::thread thread_;  // last: starts once the members above exist
};
