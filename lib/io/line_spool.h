// An append-only spool of text lines on disk: lines are appended as they are
// made, read back in order, and marked delivered ("committed") once the
// receiver acknowledged them. A delivered line is still kept until the caller
// releases it: ricepublish keeps the lines a broker acknowledged for a while
// (resend-seconds), because a broker killed before it saved them loses them,
// and sends them again after a reconnection. What is not released survives a
// restart of the process; a line torn by a crash in the middle of an append
// is detected and dropped when the spool is opened. The size limit bounds
// every line held: kept (delivered) lines make room first, then the oldest
// undelivered lines are dropped, and append says how many of those. ricepublish
// keeps its batch and health lines here (docs/mill.md, "Nothing lost").
//
// The lines held, by sequence number:
//   [first_kept, first_undelivered)      delivered, kept until released
//   [first_undelivered, next_sequence)   not delivered yet
// On disk, in the spool's folder:
//   lines      one record per line: "<sequence number> <line>\n"
//   committed  "<first undelivered> <first kept>\n" (a file of one number, as
//              older versions wrote it, means nothing kept)
// The committed file is replaced atomically (write, rename). Released records
// at the head of "lines" are removed by rewriting the file once they outweigh
// the lines held; the sequence numbers make either order of a crash during
// that rewrite safe. One LineSpool per folder at a time (a lock file
// refuses a second, in this process or another). Not thread-safe: callers
// hold their own lock.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace rice {

struct SpoolLine {
  uint64_t sequence = 0;  // increasing by one per appended line, kept across restarts
  std::string text;
};

enum class SpoolSync {
  every_line,  // fdatasync after each append: a line appended is on disk (power loss included)
  none,        // the page cache decides: survives a killed process, not a power loss
};

class LineSpool {
 public:
  // Opens the spool in folder (created if missing, one level). max_bytes
  // bounds the records held, kept and undelivered (sequence number, text and
  // newline).
  // Throws std::runtime_error naming the folder or file and the system's
  // reason when it cannot be opened or created, or when another LineSpool
  // has the folder open.
  LineSpool(const std::string& folder, uint64_t max_bytes, SpoolSync sync = SpoolSync::every_line);
  ~LineSpool();
  LineSpool(const LineSpool&) = delete;
  LineSpool& operator=(const LineSpool&) = delete;

  // Appends text (which must not hold '\n' or '\r': std::invalid_argument).
  // To keep the spool within max_bytes, kept lines are released first (oldest
  // first, counted by kept_lines_dropped), then the oldest undelivered lines
  // are dropped: returns how many of those (a line longer than max_bytes
  // alone is kept, with every older line dropped). Throws std::runtime_error
  // when the write fails.
  size_t append(const std::string& text);

  // Up to max_count lines held, kept or undelivered, oldest first, starting
  // at sequence number from (or at the oldest held line if from is older).
  std::vector<SpoolLine> read(uint64_t from, size_t max_count) const;

  // Every line with a sequence number below next_undelivered is delivered; it
  // stays kept until released. Persists the position (a restart resumes
  // there). Older positions are ignored; a position past the last line stops
  // at it.
  void commit(uint64_t next_undelivered);
  // Every kept line with a sequence number below first_kept leaves the spool
  // (never an undelivered one: a position past first_undelivered stops at
  // it). Persists the position and compacts the file when the released head
  // outweighs what is held.
  void release(uint64_t first_kept);

  uint64_t first_kept() const { return first_kept_; }
  uint64_t first_undelivered() const { return first_undelivered_; }
  uint64_t next_sequence() const { return next_sequence_; }
  size_t kept_lines() const { return kept_lines_; }
  uint64_t kept_bytes() const { return kept_bytes_; }
  size_t undelivered_lines() const { return index_.size() - kept_lines_; }
  uint64_t undelivered_bytes() const { return undelivered_bytes_; }
  // Kept lines released by append to make room, since the spool was opened.
  uint64_t kept_lines_dropped() const { return kept_lines_dropped_; }
  // Found when the spool was opened: a torn last record (no newline) and
  // records that could not be read, both dropped.
  size_t torn_lines_dropped() const { return torn_lines_dropped_; }
  size_t unreadable_lines_dropped() const { return unreadable_lines_dropped_; }
  const std::string& folder() const { return folder_; }

 private:
  struct Record {
    uint64_t sequence;
    uint64_t offset;  // of the record in the lines file
    uint64_t size;    // of the record, newline included
  };
  void recover();
  void write_committed();
  void compact();
  void drop_oldest_until_fits(uint64_t incoming_bytes, size_t& dropped);
  void pop_front();
  void update_positions();

  std::string folder_, lines_path_, committed_path_;
  uint64_t max_bytes_;
  SpoolSync sync_;
  int fd_ = -1;
  int lock_fd_ = -1;  // holds an exclusive flock on <folder>/lock while open
  uint64_t file_size_ = 0;
  std::deque<Record> index_;  // the records held, kept then undelivered, oldest first
  uint64_t first_kept_ = 0, first_undelivered_ = 0, next_sequence_ = 0;
  size_t kept_lines_ = 0;
  uint64_t kept_bytes_ = 0, undelivered_bytes_ = 0, kept_lines_dropped_ = 0;
  size_t torn_lines_dropped_ = 0, unreadable_lines_dropped_ = 0;
};

}  // namespace rice
