// ricebatch's report writer (gst/common/rice-report-writer.h): lines reach
// the file in the order queued, a job's message is posted only after its
// lines are written, and a write that fails is one element error naming the
// file, after which nothing more is written.
#include <glib/gstdio.h>
#include <gst/gst.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/rice-report-writer.h"

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct ElementWithBus {
  GstElement* element = gst_bin_new("writer-test");  // any element: the writer posts on its bus
  GstBus* bus = gst_bus_new();
  ElementWithBus() { gst_element_set_bus(element, bus); }
  ~ElementWithBus() {
    gst_element_set_bus(element, nullptr);
    gst_object_unref(bus);
    gst_object_unref(element);
  }
};

// Called in the writer's thread as each message is posted: how many lines the file holds then.
struct LinesAtPost {
  std::string path;
  std::vector<size_t> lines;
};

GstBusSyncReply count_lines_at_post(GstBus*, GstMessage* message, gpointer data) {
  auto* at = static_cast<LinesAtPost*>(data);
  if (GST_MESSAGE_TYPE(message) == GST_MESSAGE_ELEMENT) {
    const std::string text = read_all(at->path);
    at->lines.push_back(static_cast<size_t>(std::count(text.begin(), text.end(), '\n')));
  }
  return GST_BUS_PASS;
}

}  // namespace

TEST(RiceReportWriter, WritesInOrderAndPostsEachMessageAfterItsLines) {
  ElementWithBus e;
  gchar* dir = g_dir_make_tmp("rice-writer-XXXXXX", nullptr);
  ASSERT_NE(dir, nullptr);
  const std::string path = std::string(dir) + "/report.jsonl";
  LinesAtPost at{path, {}};
  gst_bus_set_sync_handler(e.bus, count_lines_at_post, &at, nullptr);
  {
    rice::LineFile file(path);
    RiceReportWriter writer(e.element);
    for (int i = 0; i < 100; ++i) {
      GstMessage* m =
          gst_message_new_element(GST_OBJECT(e.element), gst_structure_new("job", "i", G_TYPE_INT, i, nullptr));
      writer.write(&file, {"line " + std::to_string(2 * i), "line " + std::to_string(2 * i + 1)}, "test line", m);
    }
    writer.drain();
    EXPECT_FALSE(writer.failed());
    // Each message came after its own lines: when job i's message was posted the file held its 2 (i + 1) lines.
    ASSERT_EQ(at.lines.size(), 100u);
    for (size_t i = 0; i < at.lines.size(); ++i) EXPECT_GE(at.lines[i], 2 * (i + 1)) << "message " << i;
    const std::string text = read_all(path);
    for (int i = 0; i < 100; ++i) {
      GstMessage* m = gst_bus_pop_filtered(e.bus, GST_MESSAGE_ELEMENT);
      ASSERT_NE(m, nullptr) << "message " << i;
      int got = -1;
      gst_structure_get_int(gst_message_get_structure(m), "i", &got);
      EXPECT_EQ(got, i);
      gst_message_unref(m);
    }
    std::string expected;
    for (int i = 0; i < 200; ++i) expected += "line " + std::to_string(i) + "\n";
    EXPECT_EQ(text, expected);
  }
  gst_bus_set_sync_handler(e.bus, nullptr, nullptr, nullptr);
  g_remove(path.c_str());
  g_rmdir(dir);
  g_free(dir);
}

TEST(RiceReportWriter, AFullDiskIsOneErrorNamingTheFileAndStopsWriting) {
  ElementWithBus e;
  rice::LineFile full("/dev/full");  // every write fails with ENOSPC
  RiceReportWriter writer(e.element);
  writer.write(&full, {"a"}, "batch report line");
  writer.write(&full, {"b"}, "batch report line");
  // A message-only job still posts its message after the failure.
  writer.write(nullptr, {}, "warning",
               gst_message_new_element(GST_OBJECT(e.element), gst_structure_new_empty("after")));
  writer.drain();
  EXPECT_TRUE(writer.failed());
  int errors = 0, after = 0;
  while (GstMessage* m = gst_bus_pop(e.bus)) {  // in the order posted
    if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR) {
      GError* error = nullptr;
      gst_message_parse_error(m, &error, nullptr);
      EXPECT_TRUE(g_error_matches(error, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_NO_SPACE_LEFT)) << error->message;
      EXPECT_NE(std::string(error->message).find("batch report line"), std::string::npos) << error->message;
      EXPECT_NE(std::string(error->message).find("/dev/full"), std::string::npos) << error->message;
      EXPECT_EQ(after, 0) << "the error comes before the later job's message";
      g_error_free(error);
      ++errors;
    } else if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ELEMENT &&
               gst_structure_has_name(gst_message_get_structure(m), "after")) {
      ++after;
    }
    gst_message_unref(m);
  }
  EXPECT_EQ(errors, 1);
  EXPECT_EQ(after, 1);
}

int main(int argc, char** argv) {
  gst_init(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
