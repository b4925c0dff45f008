// The spool ricepublish keeps while the broker is away: lines come back in
// order, survive reopening, a torn last line is dropped, and a spool over its
// limit drops exactly the oldest lines. Delivered lines stay (kept) until
// released, across a reopening too, and make room before any undelivered one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "io/line_spool.h"

using rice::LineSpool;
using rice::SpoolSync;

namespace {

class LineSpoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (std::filesystem::temp_directory_path() / "rice-spool-XXXXXX").string();
    ASSERT_NE(mkdtemp(templ.data()), nullptr);
    folder_ = templ + "/spool";  // the spool creates its own folder
  }
  void TearDown() override { std::filesystem::remove_all(std::filesystem::path(folder_).parent_path()); }
  std::string folder_;
};

std::vector<std::string> texts(const std::vector<rice::SpoolLine>& lines) {
  std::vector<std::string> out;
  for (const auto& l : lines) out.push_back(l.text);
  return out;
}

}  // namespace

TEST_F(LineSpoolTest, ReadsLinesBackInOrderWithIncreasingSequenceNumbers) {
  LineSpool spool(folder_, 1 << 20);
  EXPECT_EQ(spool.append("a"), 0u);
  EXPECT_EQ(spool.append("b b"), 0u);
  EXPECT_EQ(spool.append("{\"batch\":2}"), 0u);
  const auto lines = spool.read(0, 10);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(texts(lines), (std::vector<std::string>{"a", "b b", "{\"batch\":2}"}));
  EXPECT_EQ(lines[0].sequence, 0u);
  EXPECT_EQ(lines[2].sequence, 2u);
  EXPECT_EQ(texts(spool.read(1, 1)), (std::vector<std::string>{"b b"}));
  EXPECT_EQ(spool.undelivered_lines(), 3u);
  // Records are "<seq> <text>\n": 4 + 6 + 14 bytes.
  EXPECT_EQ(spool.undelivered_bytes(), 4u + 6u + 14u);
}

TEST_F(LineSpoolTest, CommitAndReleaseRemoveDeliveredLinesAndReopeningResumesAfterThem) {
  {
    LineSpool spool(folder_, 1 << 20);
    for (int i = 0; i < 5; ++i) spool.append("line " + std::to_string(i));
    spool.commit(3);  // 0, 1, 2 delivered
    spool.release(3);  // and not kept
    EXPECT_EQ(spool.first_undelivered(), 3u);
    EXPECT_EQ(spool.first_kept(), 3u);
    EXPECT_EQ(texts(spool.read(0, 10)), (std::vector<std::string>{"line 3", "line 4"}));
  }
  LineSpool reopened(folder_, 1 << 20);
  EXPECT_EQ(reopened.first_undelivered(), 3u);
  EXPECT_EQ(reopened.next_sequence(), 5u);
  EXPECT_EQ(texts(reopened.read(0, 10)), (std::vector<std::string>{"line 3", "line 4"}));
  reopened.append("line 5");
  EXPECT_EQ(reopened.read(5, 1).at(0).sequence, 5u);
}

TEST_F(LineSpoolTest, AnOlderCommitIsIgnoredAndAllDeliveredLeavesNothing) {
  LineSpool spool(folder_, 1 << 20);
  for (int i = 0; i < 3; ++i) spool.append("x");
  spool.commit(2);
  spool.commit(1);
  EXPECT_EQ(spool.first_undelivered(), 2u);
  spool.commit(100);  // past the end: stops at it
  EXPECT_EQ(spool.undelivered_lines(), 0u);
  EXPECT_EQ(spool.first_undelivered(), 3u);
  EXPECT_EQ(spool.kept_lines(), 3u);
  spool.release(100);  // past the first undelivered line: stops at it
  EXPECT_EQ(spool.first_kept(), 3u);
  EXPECT_EQ(spool.kept_lines(), 0u);
  EXPECT_TRUE(spool.read(0, 10).empty());
}

TEST_F(LineSpoolTest, ATornLastLineFromACrashIsDroppedAndCounted) {
  {
    LineSpool spool(folder_, 1 << 20);
    spool.append("whole 0");
    spool.append("whole 1");
  }
  {  // a crash in the middle of the third append: no newline at the end
    std::ofstream f(folder_ + "/lines", std::ios::app | std::ios::binary);
    f << "2 {\"batch\":2,\"bro";
  }
  {
    LineSpool spool(folder_, 1 << 20);
    EXPECT_EQ(spool.torn_lines_dropped(), 1u);
    EXPECT_EQ(texts(spool.read(0, 10)), (std::vector<std::string>{"whole 0", "whole 1"}));
    EXPECT_EQ(spool.next_sequence(), 2u);
    spool.append("after");  // appended after the last whole line, not glued to the torn one
  }
  LineSpool again(folder_, 1 << 20);
  EXPECT_EQ(again.torn_lines_dropped(), 0u);
  EXPECT_EQ(texts(again.read(0, 10)), (std::vector<std::string>{"whole 0", "whole 1", "after"}));
}

TEST_F(LineSpoolTest, OverItsLimitTheOldestLinesAreDroppedAndCounted) {
  // Each record "N aaaaaaaa\n" is 11 bytes for N < 10: a 50-byte limit holds 4.
  auto owner = std::make_unique<LineSpool>(folder_, 50, SpoolSync::none);
  LineSpool& spool = *owner;
  size_t dropped = 0;
  for (int i = 0; i < 4; ++i) dropped += spool.append("aaaaaaaa");
  EXPECT_EQ(dropped, 0u);
  EXPECT_EQ(spool.append("aaaaaaaa"), 1u);  // 5 * 11 = 55 > 50: line 0 goes
  EXPECT_EQ(spool.first_undelivered(), 1u);
  EXPECT_EQ(spool.append("aaaaaaaa"), 1u);
  EXPECT_EQ(spool.read(0, 10).front().sequence, 2u);
  // One 23-byte record: 4 * 11 + 23 = 67 > 50, 3 * 11 + 23 = 56 > 50, 2 * 11 + 23 = 45 <= 50.
  EXPECT_EQ(spool.append(std::string(20, 'b')), 2u);
  const auto lines = spool.read(0, 10);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].sequence, 4u);
  EXPECT_EQ(lines[2].text, std::string(20, 'b'));
  // The drop is persisted: a reopened spool does not bring them back.
  owner.reset();
  LineSpool reopened(folder_, 50);
  EXPECT_EQ(reopened.first_undelivered(), 4u);
  EXPECT_EQ(reopened.undelivered_lines(), 3u);
}

TEST_F(LineSpoolTest, CompactionKeepsTheUndeliveredLinesAndTheFileStaysSmall) {
  auto owner = std::make_unique<LineSpool>(folder_, 1 << 20, SpoolSync::none);
  LineSpool& spool = *owner;
  const std::string text(1000, 'k');
  for (int i = 0; i < 300; ++i) {
    spool.append(text + std::to_string(i));
    if (i >= 10) {  // ten lines stay undelivered, five delivered ones kept
      spool.commit(static_cast<uint64_t>(i - 9));
      if (i >= 15) spool.release(static_cast<uint64_t>(i - 14));
    }
  }
  EXPECT_EQ(spool.kept_lines(), 5u);
  EXPECT_EQ(spool.undelivered_lines(), 10u);
  // 300 records of about 1 kB were written; the delivered head went away.
  EXPECT_LT(std::filesystem::file_size(folder_ + "/lines"), 2u * 64 * 1024 + 20000u);
  const auto lines = spool.read(0, 100);
  ASSERT_EQ(lines.size(), 15u);
  EXPECT_EQ(lines.front().text, text + "285");
  EXPECT_EQ(lines.back().text, text + "299");
  owner.reset();
  LineSpool reopened(folder_, 1 << 20);
  EXPECT_EQ(texts(reopened.read(0, 100)), texts(lines));
}

TEST_F(LineSpoolTest, ALineBreakInALineIsRefused) {
  LineSpool spool(folder_, 1 << 20);
  EXPECT_THROW(spool.append("two\nlines"), std::invalid_argument);
  EXPECT_EQ(spool.undelivered_lines(), 0u);
}

TEST_F(LineSpoolTest, AFolderThatCannotBeMadeIsAnErrorNamingIt) {
  try {
    LineSpool spool("/proc/no-such-spool/x", 100);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/no-such-spool/x"), std::string::npos) << e.what();
  }
}

TEST_F(LineSpoolTest, ASecondSpoolOnTheSameFolderIsRefusedUntilTheFirstCloses) {
  auto first = std::make_unique<LineSpool>(folder_, 1 << 20);
  first->append("one");
  try {
    LineSpool second(folder_, 1 << 20);
    FAIL() << "two spools on one folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  first.reset();
  LineSpool again(folder_, 1 << 20);
  EXPECT_EQ(again.undelivered_lines(), 1u);
}

TEST_F(LineSpoolTest, DeliveredLinesAreKeptUntilReleasedAcrossAReopening) {
  {
    LineSpool spool(folder_, 1 << 20);
    for (int i = 0; i < 6; ++i) spool.append("line " + std::to_string(i));
    spool.commit(4);   // 0..3 delivered, kept
    spool.release(1);  // 0 leaves: 1, 2, 3 kept, 4, 5 undelivered
    EXPECT_EQ(spool.first_kept(), 1u);
    EXPECT_EQ(spool.first_undelivered(), 4u);
    EXPECT_EQ(spool.kept_lines(), 3u);
    EXPECT_EQ(spool.undelivered_lines(), 2u);
    // Records "N line N\n" are 9 bytes each.
    EXPECT_EQ(spool.kept_bytes(), 27u);
    EXPECT_EQ(spool.undelivered_bytes(), 18u);
    // A reader starting at the oldest line gets the kept ones first, in order.
    EXPECT_EQ(texts(spool.read(0, 10)),
              (std::vector<std::string>{"line 1", "line 2", "line 3", "line 4", "line 5"}));
    EXPECT_EQ(texts(spool.read(4, 10)), (std::vector<std::string>{"line 4", "line 5"}));
  }
  std::ifstream committed(folder_ + "/committed");
  std::string position;
  std::getline(committed, position);
  EXPECT_EQ(position, "4 1");  // first undelivered, first kept
  LineSpool reopened(folder_, 1 << 20);
  EXPECT_EQ(reopened.first_kept(), 1u);
  EXPECT_EQ(reopened.first_undelivered(), 4u);
  EXPECT_EQ(reopened.kept_lines(), 3u);
  EXPECT_EQ(reopened.undelivered_lines(), 2u);
  EXPECT_EQ(texts(reopened.read(0, 10)),
            (std::vector<std::string>{"line 1", "line 2", "line 3", "line 4", "line 5"}));
}

TEST_F(LineSpoolTest, ACommittedFileOfOneNumberKeepsNothing) {
  {
    LineSpool spool(folder_, 1 << 20);
    for (int i = 0; i < 4; ++i) spool.append("line " + std::to_string(i));
  }
  {  // as a spool of an earlier version left it: 0 and 1 delivered
    std::ofstream f(folder_ + "/committed", std::ios::trunc);
    f << "2\n";
  }
  LineSpool spool(folder_, 1 << 20);
  EXPECT_EQ(spool.first_kept(), 2u);
  EXPECT_EQ(spool.kept_lines(), 0u);
  EXPECT_EQ(texts(spool.read(0, 10)), (std::vector<std::string>{"line 2", "line 3"}));
}

TEST_F(LineSpoolTest, OverItsLimitKeptLinesMakeRoomBeforeAnyUndeliveredLine) {
  // Records "N aaaaaaaa\n" are 11 bytes for N < 10: a 50-byte limit holds 4.
  LineSpool spool(folder_, 50, SpoolSync::none);
  for (int i = 0; i < 4; ++i) spool.append("aaaaaaaa");
  spool.commit(3);  // 0, 1, 2 kept, 3 undelivered
  EXPECT_EQ(spool.append("aaaaaaaa"), 0u);  // 55 > 50: kept line 0 goes, no undelivered line
  EXPECT_EQ(spool.kept_lines_dropped(), 1u);
  EXPECT_EQ(spool.first_kept(), 1u);
  EXPECT_EQ(spool.append("aaaaaaaa"), 0u);
  EXPECT_EQ(spool.append("aaaaaaaa"), 0u);  // kept 1 and 2 went: 3..6 undelivered
  EXPECT_EQ(spool.kept_lines(), 0u);
  EXPECT_EQ(spool.kept_lines_dropped(), 3u);
  EXPECT_EQ(spool.undelivered_lines(), 4u);
  EXPECT_EQ(spool.append("aaaaaaaa"), 1u);  // nothing kept is left: the oldest undelivered goes
  EXPECT_EQ(spool.first_undelivered(), 4u);
  EXPECT_EQ(spool.read(0, 10).front().sequence, 4u);
}
