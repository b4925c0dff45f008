// The per-frame record: shared by buffer copies and tee, copy on write, scale.
#include <gtest/gtest.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
GstBuffer* segmented_buffer() {
  GstHarness* h = gst_harness_new_parse("ricesegment");
  gst_harness_set_src_caps_str(h, gray8_caps(400, 200).c_str());
  gst_harness_push(h, buffer_from_mat(draw_ellipses(400, 200, {{{100, 100}, {79, 24}, 0}})));
  GstBuffer* out = gst_harness_pull(h);
  gst_harness_teardown(h);
  return out;
}
}  // namespace

TEST(RiceFrameMeta, CopiesShareTheRecord) {
  GstBuffer* buf = segmented_buffer();
  GstBuffer* copy = gst_buffer_copy(buf);
  ASSERT_NE(frame_of(copy), nullptr);
  EXPECT_EQ(frame_of(copy), frame_of(buf));
  gst_buffer_unref(copy);
  gst_buffer_unref(buf);
}

TEST(RiceFrameMeta, AStageDownstreamOfACopyDoesNotChangeTheOriginal) {
  GstBuffer* buf = segmented_buffer();
  GstHarness* h = gst_harness_new_parse("ricesingles");
  gst_harness_set_src_caps_str(h, gray8_caps(400, 200).c_str());
  gst_buffer_ref(buf);  // keep our reference: the element sees a shared buffer
  ASSERT_EQ(gst_harness_push(h, buf), GST_FLOW_OK);
  GstBuffer* out = gst_harness_pull(h);
  EXPECT_EQ(frame_of(out)->objects[0].status, RICE_OBJECT_STATUS_SINGLE);
  EXPECT_EQ(frame_of(buf)->objects[0].status, RICE_OBJECT_STATUS_UNKNOWN);
  gst_buffer_unref(out);
  gst_buffer_unref(buf);
  gst_harness_teardown(h);
}

TEST(RiceFrameMeta, SurvivesTeeAndQueue) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=5 width=640 height=480 ! ricesegment ! tee name=t "
      "t. ! queue ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=0 ! fakesink "
      "t. ! queue ! fakesink",
      "rice-batch");
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.messages.size(), 1u);
}

TEST(RiceFrameMeta, ScalingScalesImageCoordinates) {
  GstBuffer* buf = segmented_buffer();
  GstBuffer* dst = gst_buffer_new();
  GstVideoInfo in_info, out_info;
  gst_video_info_set_format(&in_info, GST_VIDEO_FORMAT_GRAY8, 400, 200);
  gst_video_info_set_format(&out_info, GST_VIDEO_FORMAT_GRAY8, 200, 100);
  GstVideoMetaTransform t = {&in_info, &out_info};
  GstMeta* meta = (GstMeta*)gst_buffer_get_rice_frame_meta(buf);
  ASSERT_TRUE(meta->info->transform_func(dst, meta, buf, gst_video_meta_transform_scale_get_quark(), &t));
  const RiceFrame* scaled = frame_of(dst);
  ASSERT_NE(scaled, nullptr);
  EXPECT_EQ(scaled->width, 200);
  EXPECT_NEAR(scaled->objects[0].centroid_x, frame_of(buf)->objects[0].centroid_x / 2, 1e-9);
  gst_buffer_unref(dst);
  gst_buffer_unref(buf);
}
