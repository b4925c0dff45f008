#include "rice-report-writer.h"

#include <cerrno>
#include <cstring>

RiceReportWriter::RiceReportWriter(GstElement* element) : element_(element), thread_([this] { run(); }) {}

RiceReportWriter::~RiceReportWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void RiceReportWriter::write(rice::LineFile* file, std::vector<std::string> lines, const char* what,
                             GstMessage* message) {
  Job job;
  job.file = file;
  job.what = what;
  job.lines = std::move(lines);
  job.message = message;
  std::unique_lock<std::mutex> lock(mutex_);
  space_.wait(lock, [this] { return jobs_.size() < kMaxJobs; });
  jobs_.push_back(std::move(job));
  wake_.notify_all();
}

void RiceReportWriter::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return jobs_.empty() && !busy_; });
}

void RiceReportWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty()) break;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    space_.notify_all();
    lock.unlock();
    write_job(job);
    lock.lock();
    busy_ = false;
    if (jobs_.empty()) idle_.notify_all();
  }
  idle_.notify_all();
}

void RiceReportWriter::write_job(Job& job) {
  // One write of whole lines (rice::LineFile): a killed process leaves whole lines only.
  if (job.file && !failed_.load()) {
    if (const int err = job.file->append(job.lines)) {
      failed_ = true;
      const char* location = job.file->path().c_str();
      if (err == ENOSPC)
        GST_ELEMENT_ERROR(element_, RESOURCE, NO_SPACE_LEFT,
                          ("Could not write the %s to \"%s\": %s", job.what, location, std::strerror(err)), (nullptr));
      else
        GST_ELEMENT_ERROR(element_, RESOURCE, WRITE,
                          ("Could not write the %s to \"%s\": %s", job.what, location, std::strerror(err)), (nullptr));
    }
  }
  if (job.message) gst_element_post_message(element_, job.message);
}
