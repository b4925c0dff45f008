#include "line_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rice {

LineFile::LineFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  struct stat st;
  regular_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
}

LineFile::~LineFile() {
  if (fd_ >= 0) ::close(fd_);
}

int LineFile::append(const std::vector<std::string>& lines) {
  std::string text;
  size_t size = 0;
  for (const std::string& l : lines) size += l.size() + 1;
  text.reserve(size);
  for (const std::string& l : lines) {
    text += l;
    text += '\n';
  }
  const off_t start = regular_ ? ::lseek(fd_, 0, SEEK_CUR) : -1;
  size_t done = 0;
  while (done < text.size()) {  // one write unless the kernel takes less (then the rest follows)
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      if (start >= 0 && done > 0 && ::ftruncate(fd_, start) == 0) ::lseek(fd_, start, SEEK_SET);
      return err;
    }
    done += static_cast<size_t>(n);
  }
  return 0;
}

}  // namespace rice
