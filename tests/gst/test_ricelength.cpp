// ricelength: millimetre measures of drawn kernels and the ROI metas.
#include <gtest/gtest.h>

#include <cmath>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
}  // namespace

TEST(RiceLength, MeasuresAnEllipseKernelInMillimetres) {
  // A 6.6 x 2.0 mm ellipse at 12 px/mm, at 30 degrees. The rasterised ellipse's
  // extent is within about a pixel (0.08 mm) of the drawn axes.
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {6.6 * 12, 2.0 * 12}, 30}});
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength pixels-per-mm=12", img);
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 1u);
  const RiceObject& o = f->objects[0];
  ASSERT_EQ(o.status, RICE_OBJECT_STATUS_SINGLE);
  EXPECT_NEAR(o.length_mm, 6.6, 0.1);
  EXPECT_NEAR(o.width_mm, 2.0, 0.1);
  EXPECT_NEAR(o.area_mm2, M_PI / 4 * 6.6 * 2.0, 0.05 * M_PI / 4 * 6.6 * 2.0);
  // The length line runs at the kernel's angle.
  EXPECT_NEAR(std::atan2(o.length_y1 - o.length_y0, o.length_x1 - o.length_x0) * 180 / M_PI, 30.0, 3.0);
  EXPECT_DOUBLE_EQ(f->pixels_per_mm, 12.0);
  EXPECT_TRUE(f->stages & RICE_STAGE_LENGTH);

  // One region-of-interest meta of type rice-grain with the same figures.
  GstVideoRegionOfInterestMeta* roi = gst_buffer_get_video_region_of_interest_meta_id(out, 0);
  ASSERT_NE(roi, nullptr);
  EXPECT_EQ(roi->roi_type, g_quark_from_string("rice-grain"));
  const GstStructure* s = gst_video_region_of_interest_meta_get_param(roi, "rice-grain");
  ASSERT_NE(s, nullptr);
  double length = 0;
  ASSERT_TRUE(gst_structure_get_double(s, "length-mm", &length));
  EXPECT_DOUBLE_EQ(length, o.length_mm);
  EXPECT_STREQ(gst_structure_get_string(s, "status"), "single");
  EXPECT_NE(gst_video_region_of_interest_meta_get_param(roi, "detection"), nullptr);
  gst_buffer_unref(out);
}

TEST(RiceLength, ScaleDividesTheLength) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {79, 24}, 0}});
  GstBuffer* a = run_chain("ricesegment ! ricesingles ! ricelength pixels-per-mm=12", img);
  GstBuffer* b = run_chain("ricesegment ! ricesingles max-length-mm=20 max-width-mm=10 ! ricelength pixels-per-mm=6", img);
  EXPECT_NEAR(frame_of(b)->objects[0].length_mm, 2.0 * frame_of(a)->objects[0].length_mm, 1e-9);
  gst_buffer_unref(a);
  gst_buffer_unref(b);
}

TEST(RiceLength, OnlySinglesAreMeasured) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 100}, {79, 24}, 0}, {{200, 122}, {79, 24}, 0}});
  GstBuffer* out = run_chain("ricesegment clump-area=4000 ! ricesingles ! ricelength", img);
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 1u);
  EXPECT_EQ(f->objects[0].status, RICE_OBJECT_STATUS_TOUCHING);
  EXPECT_TRUE(std::isnan(f->objects[0].length_mm));
  EXPECT_EQ(gst_buffer_get_n_meta(out, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE), 0u);
  gst_buffer_unref(out);
}

TEST(RiceLength, NeedsRicesinglesUpstream) {
  RunResult r = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesegment ! ricelength ! fakesink");
  EXPECT_NE(r.error.find("ricesingles"), std::string::npos) << r.error;
}
