// A report file written in whole lines, for files a pipeline appends to for
// months: each append is one write(2) of whole lines, each ending in '\n',
// so that a process killed between appends leaves only whole lines, and a
// write that fails (a full disk, a file size limit) takes the file back to
// the end of its last whole line before the error is returned. Lines must not
// hold '\n' themselves.
//
// Left to chance: Linux may cut a write of more than one page short when the
// process is killed (SIGKILL) during the copy itself, a window of
// microseconds per append; docs/robustness.md.
#pragma once

#include <string>
#include <vector>

namespace rice {

class LineFile {
 public:
  // Creates or truncates path; throws std::runtime_error naming it and why.
  explicit LineFile(const std::string& path);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  // Appends the lines in one write; returns 0, or the errno of the failure
  // (the file then ends where it ended before this call, if it is a regular
  // file).
  int append(const std::vector<std::string>& lines);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  bool regular_ = false;  // a regular file can be cut back after a failed write
};

}  // namespace rice
