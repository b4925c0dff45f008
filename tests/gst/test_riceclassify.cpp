// riceclassify: the length rule on drawn kernels.
#include <gtest/gtest.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
const RiceObject* object_at_x(const RiceFrame* f, double x) {
  for (guint i = 0; i < f->n_objects; ++i)
    if (std::abs(f->objects[i].centroid_x - x) < 3) return &f->objects[i];
  return nullptr;
}
// A 6.6 mm head kernel at x = 100 and a 4.0 mm broken one at x = 300 (12 px/mm).
const cv::Mat kImg = draw_ellipses(400, 200, {{{100, 100}, {79.2, 24}, 0}, {{300, 100}, {48, 24}, 0}});
}  // namespace

TEST(RiceClassify, ThreeQuartersOfHeadLengthByDefault) {
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength ! riceclassify head-length-mm=6.6", kImg);
  const RiceFrame* f = frame_of(out);
  EXPECT_NEAR(f->threshold_mm, 4.95, 1e-12);
  EXPECT_EQ(object_at_x(f, 100)->grain_class, RICE_GRAIN_CLASS_HEAD);
  EXPECT_EQ(object_at_x(f, 100)->p_broken, 0.0);
  EXPECT_EQ(object_at_x(f, 300)->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_EQ(object_at_x(f, 300)->p_broken, 1.0);
  const GstStructure* s = gst_video_region_of_interest_meta_get_param(
      gst_buffer_get_video_region_of_interest_meta_id(out, (gint)object_at_x(f, 300)->id), "rice-grain");
  ASSERT_NE(s, nullptr);
  EXPECT_STREQ(gst_structure_get_string(s, "class"), "broken");
  gst_buffer_unref(out);
}

TEST(RiceClassify, ExplicitThreshold) {
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength ! riceclassify broken-threshold-mm=7", kImg);
  const RiceFrame* f = frame_of(out);
  EXPECT_EQ(object_at_x(f, 100)->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_DOUBLE_EQ(f->threshold_mm, 7.0);
  gst_buffer_unref(out);
}

TEST(RiceClassify, NeedsRicelengthUpstream) {
  RunResult r = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesegment ! ricesingles ! "
      "riceclassify ! fakesink");
  EXPECT_NE(r.error.find("ricelength"), std::string::npos) << r.error;
}
