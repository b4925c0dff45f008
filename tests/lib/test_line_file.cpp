#include "io/line_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace rice;

namespace {

std::string temp_path(const char* name) {
  char tmpl[] = "/tmp/test_line_file-XXXXXX";
  const char* dir = mkdtemp(tmpl);
  return std::string(dir ? dir : "/tmp") + "/" + name;
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(LineFile, AppendsWholeLinesEachEndingInANewline) {
  const std::string path = temp_path("lines.jsonl");
  {
    LineFile f(path);
    EXPECT_EQ(f.append({"{\"a\":1}", "{\"b\":2}"}), 0);
    EXPECT_EQ(f.append({}), 0);
    EXPECT_EQ(f.append({"{\"c\":3}"}), 0);
    // On disk before the file is closed: nothing waits in a buffer.
    EXPECT_EQ(contents(path), "{\"a\":1}\n{\"b\":2}\n{\"c\":3}\n");
  }
  EXPECT_EQ(contents(path), "{\"a\":1}\n{\"b\":2}\n{\"c\":3}\n");
}

TEST(LineFile, TruncatesAnExistingFile) {
  const std::string path = temp_path("old.jsonl");
  std::ofstream(path) << "old line\n";
  LineFile f(path);
  EXPECT_EQ(f.append({"new"}), 0);
  EXPECT_EQ(contents(path), "new\n");
}

TEST(LineFile, AFileThatCannotBeOpenedIsAnErrorNamingIt) {
  try {
    LineFile f("/nonexistent-folder/report.jsonl");
    FAIL() << "opened";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent-folder/report.jsonl"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

TEST(LineFile, AFullDiskIsNoSpaceLeft) {
  LineFile f("/dev/full");
  EXPECT_EQ(f.append({"a line"}), ENOSPC);
  EXPECT_EQ(f.path(), "/dev/full");
}

// A write the kernel takes only in part (here: past the file size limit, 100
// bytes, after 60 whole bytes) is undone: the file keeps its whole lines.
TEST(LineFile, AWriteThatFailsHalfWayLeavesTheFileAtItsLastWholeLine) {
  const std::string path = temp_path("limited.jsonl");
  LineFile f(path);
  const std::string line29(29, 'x');  // 30 bytes with its '\n'
  ASSERT_EQ(f.append({line29, line29}), 0);
  struct rlimit old_limit;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  struct rlimit limit = old_limit;
  limit.rlim_cur = 100;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  const int err = f.append({line29, line29});  // bytes 60..119: the kernel takes 40, then refuses
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(err, EFBIG);
  EXPECT_EQ(contents(path), line29 + "\n" + line29 + "\n");
  // Later appends go on from the last whole line.
  EXPECT_EQ(f.append({"z"}), 0);
  EXPECT_EQ(contents(path), line29 + "\n" + line29 + "\nz\n");
}
