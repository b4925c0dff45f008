// The rice-warning messages of ricebatch and ricehealth
// (gst/common/rice-warning-message.h), field by field as docs/reports.md
// ("Warnings") and docs/health.md ("Messages") give them.
#include <gst/base/gstbasetransform.h>
#include <gst/gst.h>
#include <gtest/gtest.h>

#include <string>

#include "common/rice-warning-message.h"

GST_DEBUG_CATEGORY_STATIC(test_category);

namespace {

// identity is a GstBaseTransform; its segment starts at 0 in TIME, so stream and running time equal ts.
GstBaseTransform* transform() {
  GstElement* e = gst_element_factory_make("identity", "t");
  if (!e) return nullptr;
  gst_segment_init(&GST_BASE_TRANSFORM(e)->segment, GST_FORMAT_TIME);
  return GST_BASE_TRANSFORM(e);
}

std::string field(const GstStructure* s, const char* name) {
  const char* v = gst_structure_get_string(s, name);
  return v ? v : "(none)";
}

guint64 number(const GstStructure* s, const char* name) {
  guint64 v = 0;
  EXPECT_TRUE(gst_structure_get_uint64(s, name, &v)) << name;
  return v;
}

}  // namespace

TEST(RiceWarningMessage, ABatchWarningStartsWithAGStreamerWarningAndAnElementMessage) {
  GstBaseTransform* t = transform();
  ASSERT_NE(t, nullptr) << "identity (coreelements) not found";
  rice::WarningChange c{"few_singles", "The batch needs more kernels.", true};
  const RiceWarningMessages m = rice_warning_messages(t, test_category, c, RiceWarningPlace::batch, 3, 2 * GST_SECOND);
  ASSERT_NE(m.warning, nullptr);
  GError* error = nullptr;
  gchar* debug = nullptr;
  gst_message_parse_warning(m.warning, &error, &debug);
  EXPECT_TRUE(g_error_matches(error, GST_STREAM_ERROR, GST_STREAM_ERROR_FAILED));
  EXPECT_STREQ(error->message, "The batch needs more kernels.");
  EXPECT_STREQ(debug, "code=few_singles batch=3 (docs/reports.md, \"Warnings\")");
  g_error_free(error);
  g_free(debug);
  ASSERT_NE(m.element, nullptr);
  const GstStructure* s = gst_message_get_structure(m.element);
  EXPECT_TRUE(gst_structure_has_name(s, "rice-warning"));
  EXPECT_EQ(gst_structure_n_fields(s), 7);  // code, state, message, batch, three times
  EXPECT_EQ(field(s, "code"), "few_singles");
  EXPECT_EQ(field(s, "state"), "started");
  EXPECT_EQ(field(s, "message"), "The batch needs more kernels.");
  EXPECT_EQ(number(s, "batch"), 3u);
  EXPECT_FALSE(gst_structure_has_field(s, "frame"));
  EXPECT_EQ(number(s, "timestamp"), 2 * GST_SECOND);
  EXPECT_EQ(number(s, "stream-time"), 2 * GST_SECOND);
  EXPECT_EQ(number(s, "running-time"), 2 * GST_SECOND);
  gst_message_unref(m.warning);
  gst_message_unref(m.element);
  gst_object_unref(t);
}

TEST(RiceWarningMessage, ARigConditionCarriesItsFrameAndItsEndOnlyTheElementMessage) {
  GstBaseTransform* t = transform();
  ASSERT_NE(t, nullptr) << "identity (coreelements) not found";
  rice::WarningChange start{"light_drift", "Kernels are dimmer.", true};
  RiceWarningMessages m = rice_warning_messages(t, test_category, start, RiceWarningPlace::frame, 41, GST_SECOND);
  ASSERT_NE(m.warning, nullptr);
  gchar* debug = nullptr;
  gst_message_parse_warning(m.warning, nullptr, &debug);
  EXPECT_STREQ(debug, "code=light_drift frame=41 (docs/health.md)");
  g_free(debug);
  EXPECT_EQ(number(gst_message_get_structure(m.element), "frame"), 41u);
  EXPECT_FALSE(gst_structure_has_field(gst_message_get_structure(m.element), "batch"));
  gst_message_unref(m.warning);
  gst_message_unref(m.element);

  rice::WarningChange end{"light_drift", "Kernels are dimmer.", false};
  m = rice_warning_messages(t, test_category, end, RiceWarningPlace::frame, 90, GST_CLOCK_TIME_NONE);
  EXPECT_EQ(m.warning, nullptr);
  ASSERT_NE(m.element, nullptr);
  const GstStructure* s = gst_message_get_structure(m.element);
  EXPECT_EQ(field(s, "state"), "ended");
  EXPECT_EQ(number(s, "frame"), 90u);
  EXPECT_EQ(number(s, "timestamp"), GST_CLOCK_TIME_NONE);  // at end of stream: no time
  gst_message_unref(m.element);
  gst_object_unref(t);
}

int main(int argc, char** argv) {
  gst_init(&argc, &argv);
  GST_DEBUG_CATEGORY_INIT(test_category, "test-rice-warning", 0, "test");
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
