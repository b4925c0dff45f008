#include "io/line_spool.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rice {

namespace {

// The released head is rewritten away once it is at least this large and
// outweighs the tail held: the file stays under about twice its limit.
constexpr uint64_t kMinCompactBytes = 64 * 1024;

std::runtime_error system_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " \"" + path + "\": " + std::strerror(errno));
}

void write_all(int fd, const char* data, size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw system_error("Could not write the spool file", path);
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
}

std::string record_of(uint64_t sequence, const std::string& text) {
  return std::to_string(sequence) + " " + text + "\n";
}

// "123 text" -> 123 and the text's offset; false when it does not start so.
bool parse_sequence(const std::string& record, uint64_t& sequence, size_t& text_offset) {
  size_t i = 0;
  sequence = 0;
  while (i < record.size() && record[i] >= '0' && record[i] <= '9' && i < 20) {
    sequence = sequence * 10 + static_cast<uint64_t>(record[i] - '0');
    ++i;
  }
  if (i == 0 || i >= record.size() || record[i] != ' ') return false;
  text_offset = i + 1;
  return true;
}

}  // namespace

LineSpool::LineSpool(const std::string& folder, uint64_t max_bytes, SpoolSync sync)
    : folder_(folder),
      lines_path_(folder + "/lines"),
      committed_path_(folder + "/committed"),
      max_bytes_(max_bytes),
      sync_(sync) {
  if (folder.empty()) throw std::runtime_error("The spool folder is not set");
  if (::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST)
    throw system_error("Could not create the spool folder", folder);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error("The spool location \"" + folder + "\" is not a folder");
  // One spool, one writer: a second element or process on the same folder would interleave lines.
  const std::string lock_path = folder + "/lock";
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (lock_fd_ < 0) throw system_error("Could not open the spool's lock file", lock_path);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw std::runtime_error("The spool \"" + folder +
                             "\" is in use by another publisher (give each its own "
                             "spool-location)");
  }
  fd_ = ::open(lines_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd_ < 0) {
    ::close(lock_fd_);
    throw system_error("Could not open the spool file", lines_path_);
  }
  try {
    recover();
  } catch (...) {
    ::close(fd_);
    ::close(lock_fd_);
    throw;
  }
}

LineSpool::~LineSpool() {
  if (fd_ >= 0) ::close(fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

void LineSpool::recover() {
  // "<first undelivered> <first kept>"; a missing or unreadable file means
  // nothing was delivered yet, a missing second number nothing kept.
  uint64_t committed_kept = 0;
  bool have_kept = false;
  if (FILE* f = std::fopen(committed_path_.c_str(), "r")) {
    unsigned long long undelivered = 0, kept = 0;
    const int got = std::fscanf(f, "%llu %llu", &undelivered, &kept);
    if (got >= 1) first_undelivered_ = undelivered;
    if (got == 2 && kept <= undelivered) {
      committed_kept = kept;
      have_kept = true;
    }
    std::fclose(f);
  }
  if (!have_kept) committed_kept = first_undelivered_;
  next_sequence_ = first_undelivered_;

  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw system_error("Could not read the spool file", lines_path_);
  std::string content(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < content.size()) {
    const ssize_t n = ::pread(fd_, &content[got], content.size() - got, static_cast<off_t>(got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw system_error("Could not read the spool file", lines_path_);
    got += static_cast<size_t>(n);
  }
  size_t start = 0;
  uint64_t last_sequence = 0;
  bool any = false;
  while (start < content.size()) {
    const size_t end = content.find('\n', start);
    if (end == std::string::npos) {
      // A record without its newline: the process died in the middle of an append.
      ++torn_lines_dropped_;
      break;
    }
    const std::string record = content.substr(start, end - start);
    uint64_t sequence = 0;
    size_t text_offset = 0;
    if (!parse_sequence(record, sequence, text_offset) || (any && sequence <= last_sequence)) {
      ++unreadable_lines_dropped_;
    } else {
      any = true;
      last_sequence = sequence;
      const uint64_t size = end - start + 1;
      if (sequence >= committed_kept) {
        index_.push_back({sequence, start, size});
        if (sequence < first_undelivered_) {
          ++kept_lines_;
          kept_bytes_ += size;
        } else {
          undelivered_bytes_ += size;
        }
      }
      if (sequence + 1 > next_sequence_) next_sequence_ = sequence + 1;
    }
    start = end + 1;
  }
  file_size_ = start;
  if (file_size_ < content.size() && ::ftruncate(fd_, static_cast<off_t>(file_size_)) != 0)
    throw system_error("Could not drop the torn last line of the spool file", lines_path_);
  update_positions();
}

void LineSpool::update_positions() {
  first_kept_ = index_.empty() ? next_sequence_ : index_.front().sequence;
  first_undelivered_ = kept_lines_ < index_.size() ? index_[kept_lines_].sequence : next_sequence_;
}

void LineSpool::pop_front() {
  const Record& r = index_.front();
  if (kept_lines_ > 0) {
    --kept_lines_;
    kept_bytes_ -= r.size;
  } else {
    undelivered_bytes_ -= r.size;
  }
  index_.pop_front();
}

size_t LineSpool::append(const std::string& text) {
  if (text.find_first_of("\n\r") != std::string::npos)
    throw std::invalid_argument("A spool line must not hold a line break");
  const std::string record = record_of(next_sequence_, text);
  size_t dropped = 0;
  const size_t held_before = index_.size();
  drop_oldest_until_fits(record.size(), dropped);
  const bool made_room = index_.size() < held_before;
  if (made_room) write_committed();
  if (::lseek(fd_, static_cast<off_t>(file_size_), SEEK_SET) < 0)
    throw system_error("Could not write the spool file", lines_path_);
  write_all(fd_, record.data(), record.size(), lines_path_);
  if (sync_ == SpoolSync::every_line && ::fdatasync(fd_) != 0)
    throw system_error("Could not flush the spool file", lines_path_);
  index_.push_back({next_sequence_, file_size_, record.size()});
  file_size_ += record.size();
  undelivered_bytes_ += record.size();
  ++next_sequence_;
  update_positions();
  if (made_room) compact();
  return dropped;
}

void LineSpool::drop_oldest_until_fits(uint64_t incoming_bytes, size_t& dropped) {
  // Kept lines were delivered: they make room before any undelivered line does.
  while (!index_.empty() && kept_bytes_ + undelivered_bytes_ + incoming_bytes > max_bytes_) {
    if (kept_lines_ > 0)
      ++kept_lines_dropped_;
    else
      ++dropped;
    pop_front();
  }
  update_positions();
}

std::vector<SpoolLine> LineSpool::read(uint64_t from, size_t max_count) const {
  std::vector<SpoolLine> lines;
  auto first = std::lower_bound(index_.begin(), index_.end(), from,
                                [](const Record& r, uint64_t sequence) { return r.sequence < sequence; });
  for (auto it = first; it != index_.end() && lines.size() < max_count; ++it) {
    const Record& r = *it;
    std::string record(static_cast<size_t>(r.size), '\0');
    size_t got = 0;
    while (got < record.size()) {
      const ssize_t n = ::pread(fd_, &record[got], record.size() - got, static_cast<off_t>(r.offset + got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw system_error("Could not read the spool file", lines_path_);
      got += static_cast<size_t>(n);
    }
    uint64_t sequence = 0;
    size_t text_offset = 0;
    if (!parse_sequence(record, sequence, text_offset) || sequence != r.sequence)
      throw std::runtime_error("The spool file \"" + lines_path_ + "\" changed under the spool");
    lines.push_back({sequence, record.substr(text_offset, record.size() - text_offset - 1)});
  }
  return lines;
}

void LineSpool::commit(uint64_t next_undelivered) {
  if (next_undelivered <= first_undelivered_) return;
  while (kept_lines_ < index_.size() && index_[kept_lines_].sequence < next_undelivered) {
    const uint64_t size = index_[kept_lines_].size;
    undelivered_bytes_ -= size;
    kept_bytes_ += size;
    ++kept_lines_;
  }
  update_positions();
  write_committed();
}

void LineSpool::release(uint64_t first_kept) {
  first_kept = std::min(first_kept, first_undelivered_);
  if (first_kept <= first_kept_) return;
  while (kept_lines_ > 0 && index_.front().sequence < first_kept) pop_front();
  update_positions();
  write_committed();
  compact();
}

void LineSpool::write_committed() {
  const std::string temporary = committed_path_ + ".new";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw system_error("Could not write the spool position", temporary);
  const std::string text = std::to_string(first_undelivered_) + " " + std::to_string(first_kept_) + "\n";
  try {
    write_all(fd, text.data(), text.size(), temporary);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  if (std::rename(temporary.c_str(), committed_path_.c_str()) != 0)
    throw system_error("Could not replace the spool position", committed_path_);
}

void LineSpool::compact() {
  const uint64_t delivered_head = index_.empty() ? file_size_ : index_.front().offset;
  if (delivered_head < kMinCompactBytes || delivered_head < kept_bytes_ + undelivered_bytes_) return;
  // The tail held (kept and undelivered) into a new file, which then replaces the old one.
  const std::string temporary = lines_path_ + ".new";
  const int fd = ::open(temporary.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw system_error("Could not compact the spool file", temporary);
  std::string tail(static_cast<size_t>(file_size_ - delivered_head), '\0');
  size_t got = 0;
  while (got < tail.size()) {
    const ssize_t n = ::pread(fd_, &tail[got], tail.size() - got, static_cast<off_t>(delivered_head + got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw system_error("Could not read the spool file", lines_path_);
    }
    got += static_cast<size_t>(n);
  }
  try {
    write_all(fd, tail.data(), tail.size(), temporary);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (sync_ == SpoolSync::every_line) ::fdatasync(fd);
  if (std::rename(temporary.c_str(), lines_path_.c_str()) != 0) {
    ::close(fd);
    throw system_error("Could not replace the spool file", lines_path_);
  }
  ::close(fd_);
  fd_ = fd;
  for (Record& r : index_) r.offset -= delivered_head;
  file_size_ -= delivered_head;
}

}  // namespace rice
