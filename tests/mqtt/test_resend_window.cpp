// The window of acknowledged lines ricepublish sends again after a
// reconnection: a line leaves it only once it was acknowledged at least the
// window's length ago on the connection that is up now; a new connection
// restarts every line's time; length 0 keeps nothing. With the spool: the
// released lines leave, the kept ones come back first, in order.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/line_spool.h"
#include "mqtt/resend_window.h"

using namespace std::chrono_literals;
using rice::ResendWindow;

namespace {

const ResendWindow::Clock::time_point t0{};  // an arbitrary origin: the window only compares times

}  // namespace

TEST(ResendWindow, ALineLeavesOnlyOnceAcknowledgedTheWindowsLengthAgo) {
  ResendWindow window(60s);
  window.acknowledged(3, t0);         // lines 0..2 at 0 s
  window.acknowledged(5, t0 + 10s);   // 3, 4 at 10 s
  window.acknowledged(9, t0 + 30s);   // 5..8 at 30 s
  EXPECT_EQ(window.keep_from(t0 + 59s), 0u);  // nothing is 60 s old yet
  EXPECT_EQ(window.keep_from(t0 + 60s), 3u);  // 0..2 are: keep from 3
  EXPECT_EQ(window.keep_from(t0 + 69s), 0u);  // nothing more (0 = nothing to release)
  EXPECT_EQ(window.keep_from(t0 + 95s), 9u);  // 3, 4 are 85 s old, 5..8 65 s: all go
  EXPECT_EQ(window.keep_from(t0 + 200s), 0u);
}

TEST(ResendWindow, ANewConnectionForgetsEveryEarlierAcknowledgement) {
  ResendWindow window(60s);
  window.acknowledged(4, t0);
  window.new_connection();  // the broker that acknowledged them may have died unsaved
  EXPECT_EQ(window.keep_from(t0 + 1000s), 0u);
  // Sent again on the new connection at 1000 s, they count from then.
  window.acknowledged(4, t0 + 1000s);
  EXPECT_EQ(window.keep_from(t0 + 1059s), 0u);
  EXPECT_EQ(window.keep_from(t0 + 1060s), 4u);
}

TEST(ResendWindow, AnOlderOrRepeatedPositionAddsNothing) {
  ResendWindow window(10s);
  window.acknowledged(5, t0);
  window.acknowledged(5, t0 + 8s);  // no new line: 0..4 still count from 0 s
  window.acknowledged(2, t0 + 9s);
  EXPECT_EQ(window.keep_from(t0 + 10s), 5u);
  EXPECT_EQ(window.keep_from(t0 + 100s), 0u);
}

TEST(ResendWindow, LengthZeroReleasesALineAsSoonAsItIsAcknowledged) {
  ResendWindow window(0s);
  window.acknowledged(7, t0 + 5s);
  EXPECT_EQ(window.keep_from(t0 + 5s), 7u);
}

TEST(ResendWindow, WithTheSpoolTheKeptLinesComeBackFirstAndTheOldOnesLeave) {
  std::string templ = (std::filesystem::temp_directory_path() / "rice-window-XXXXXX").string();
  ASSERT_NE(mkdtemp(templ.data()), nullptr);
  {
    rice::LineSpool spool(templ + "/spool", 1 << 20, rice::SpoolSync::none);
    ResendWindow window(30s);
    for (int i = 0; i < 10; ++i) spool.append("line " + std::to_string(i));
    // Connection 1 acknowledges 0..5 at 0 s and 6..7 at 20 s; 8, 9 not yet.
    spool.commit(6);
    window.acknowledged(6, t0);
    spool.commit(8);
    window.acknowledged(8, t0 + 20s);
    spool.release(window.keep_from(t0 + 31s));  // 0..5 are 31 s old: they leave
    EXPECT_EQ(spool.first_kept(), 6u);
    EXPECT_EQ(spool.kept_lines(), 2u);
    EXPECT_EQ(spool.undelivered_lines(), 2u);
    // The broker dies; connection 2 comes at 40 s and sends from the first kept line.
    window.new_connection();
    spool.release(window.keep_from(t0 + 60s));  // 6, 7 were acknowledged only on the old connection: kept
    EXPECT_EQ(spool.first_kept(), 6u);
    const auto resent = spool.read(0, 10);
    ASSERT_EQ(resent.size(), 4u);
    for (size_t i = 0; i < resent.size(); ++i) EXPECT_EQ(resent[i].sequence, 6u + i);
    spool.commit(10);
    window.acknowledged(10, t0 + 61s);
    spool.release(window.keep_from(t0 + 90s));
    EXPECT_EQ(spool.kept_lines(), 4u);
    spool.release(window.keep_from(t0 + 91s));
    EXPECT_EQ(spool.kept_lines(), 0u);
    EXPECT_EQ(spool.first_kept(), 10u);
    EXPECT_TRUE(spool.read(0, 10).empty());
  }
  std::filesystem::remove_all(templ);
}
