// riceoverlay: colour pictures of what the chain saw, drawn from the metas.
#include <gtest/gtest.h>

#include <string>

#include "gst_test_support.h"

using namespace rice_test;

namespace {

const char* kMeasure = "ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify head-length-mm=6.6";

// Pushes one grey frame through description and pulls the colour output
// negotiated with out_caps (e.g. "video/x-raw,format=RGBx").
GstBuffer* run_overlay(const std::string& description, const cv::Mat& frame, const std::string& out_caps,
                       GstVideoInfo* out_info) {
  GstHarness* h = gst_harness_new_parse(description.c_str());
  gst_harness_set_src_caps_str(h, (frame.type() == CV_16UC1 ? gray16_caps(frame.cols, frame.rows)
                                                              : gray8_caps(frame.cols, frame.rows))
                                      .c_str());
  gst_harness_set_sink_caps_str(h, out_caps.c_str());
  EXPECT_EQ(gst_harness_push(h, buffer_from_mat(frame)), GST_FLOW_OK);
  GstBuffer* out = gst_harness_pull(h);
  GstCaps* caps = gst_pad_get_current_caps(h->sinkpad);
  gst_video_info_from_caps(out_info, caps);
  gst_caps_unref(caps);
  gst_harness_teardown(h);
  return out;
}

// Pixel (x, y) of a mapped four-byte frame.
cv::Vec4b pixel(GstBuffer* buf, const GstVideoInfo* info, int x, int y) {
  GstVideoFrame f;
  gst_video_frame_map(&f, info, buf, GST_MAP_READ);
  const guint8* p = static_cast<const guint8*>(GST_VIDEO_FRAME_PLANE_DATA(&f, 0)) +
                    (size_t)y * GST_VIDEO_FRAME_PLANE_STRIDE(&f, 0) + 4 * x;
  const cv::Vec4b v(p[0], p[1], p[2], p[3]);
  gst_video_frame_unmap(&f);
  return v;
}

}  // namespace

// A head kernel (80 px = 6.7 mm >= tau 4.95 mm): tinted green, its length line
// yellow along its axis; the background keeps its grey.
TEST(RiceOverlay, DrawsAHeadKernelWithItsLengthLineInRgbx) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {80, 24}, 0}}, 15, 200);
  GstVideoInfo info;
  GstBuffer* out =
      run_overlay(std::string(kMeasure) + " ! riceoverlay legend=false", img, "video/x-raw,format=RGBx", &info);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(GST_VIDEO_INFO_FORMAT(&info), GST_VIDEO_FORMAT_RGBx);
  EXPECT_EQ(GST_VIDEO_INFO_WIDTH(&info), 400);
  EXPECT_EQ(GST_VIDEO_INFO_HEIGHT(&info), 300);
  // Off the axis, inside: 200 * (40, 220, 40) / 255.
  EXPECT_EQ(pixel(out, &info, 200, 156), cv::Vec4b(31, 173, 31, 255));
  // On the axis: the length line's colour.
  EXPECT_EQ(pixel(out, &info, 200, 150), cv::Vec4b(255, 255, 0, 255));
  EXPECT_EQ(pixel(out, &info, 10, 10), cv::Vec4b(15, 15, 15, 255));
  // The record stays on the picture for whoever reads it downstream.
  EXPECT_NE(frame_of(out), nullptr);
  gst_buffer_unref(out);
}

// GRAY16_LE from a Mono12 camera: measured as the GRAY8 frame is, and shown
// with gray16-significant-bits=12 mapping 0..4095 onto 0..255 (15 * 4095 / 255
// = 240.9 counts: stored 241, shown round(241 * 255 / 4095) = 15).
TEST(RiceOverlay, DrawsGray16FramesWithTheirSignificantBits) {
  const cv::Mat img8 = draw_ellipses(400, 300, {{{200, 150}, {80, 24}, 0}}, 15, 200);
  cv::Mat img16;
  img8.convertTo(img16, CV_16U, 4095.0 / 255.0);
  GstVideoInfo info;
  GstBuffer* out = run_overlay(std::string(kMeasure) + " ! riceoverlay legend=false gray16-significant-bits=12", img16,
                               "video/x-raw,format=RGBx", &info);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(pixel(out, &info, 200, 156), cv::Vec4b(31, 173, 31, 255));  // a head, as from GRAY8
  EXPECT_EQ(pixel(out, &info, 200, 150), cv::Vec4b(255, 255, 0, 255));  // its length line
  EXPECT_EQ(pixel(out, &info, 10, 10), cv::Vec4b(15, 15, 15, 255));
  gst_buffer_unref(out);
}

// A broken kernel (40 px = 3.3 mm) in a colour set by property, in BGRx.
TEST(RiceOverlay, BrokenKernelInThePropertyColourInBgrx) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {40, 24}, 0}}, 15, 200);
  GstVideoInfo info;
  GstBuffer* out = run_overlay(std::string(kMeasure) + " ! riceoverlay legend=false colour-broken=0xff0000", img,
                               "video/x-raw,format=BGRx", &info);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(GST_VIDEO_INFO_FORMAT(&info), GST_VIDEO_FORMAT_BGRx);
  EXPECT_EQ(pixel(out, &info, 200, 156), cv::Vec4b(0, 0, 200, 255));
  gst_buffer_unref(out);
}

// A width of 1361: the grey input's rows are padded to 1364 bytes.
TEST(RiceOverlay, HonoursThePlaneStrides) {
  const cv::Mat img = draw_ellipses(1361, 100, {{{1300, 50}, {80, 24}, 0}}, 15, 200);
  GstVideoInfo info;
  GstBuffer* out =
      run_overlay(std::string(kMeasure) + " ! riceoverlay legend=false", img, "video/x-raw,format=BGRx", &info);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(GST_VIDEO_INFO_WIDTH(&info), 1361);
  EXPECT_EQ(pixel(out, &info, 1360, 99), cv::Vec4b(15, 15, 15, 255));
  EXPECT_EQ(pixel(out, &info, 1300, 56), cv::Vec4b(31, 173, 31, 255));
  gst_buffer_unref(out);
}

// The legend shows ricebatch's figures: ricebatch attaches them to the buffer.
TEST(RiceOverlay, LegendReadsTheFiguresRicebatchAttached) {
  const cv::Mat img = draw_ellipses(1360, 1024, {{{600, 500}, {80, 24}, 0}, {{900, 500}, {40, 24}, 0}}, 15, 200);
  GstVideoInfo info;
  GstBuffer* out = run_overlay(std::string(kMeasure) + " ! ricebatch batch-grains=2 ! riceoverlay", img,
                               "video/x-raw,format=BGRx", &info);
  ASSERT_NE(out, nullptr);
  GstCustomMeta* m = gst_buffer_get_custom_meta(out, "RiceBatchFiguresMeta");
  ASSERT_NE(m, nullptr);
  const GstStructure* s = gst_custom_meta_get_structure(m);
  gboolean has_batch = FALSE;
  guint64 kernels = 0;
  double pct = -1;
  gst_structure_get_boolean(s, "has-batch", &has_batch);
  gst_structure_get_uint64(s, "kernels", &kernels);
  gst_structure_get_double(s, "broken-pct", &pct);
  EXPECT_TRUE(has_batch);  // the batch of 2 closed with this frame
  EXPECT_EQ(kernels, 2u);
  EXPECT_DOUBLE_EQ(pct, 50.0);  // one head, one broken
  // Behind the legend the picture is darkened: 15 * 90 / 255 = 5.3.
  EXPECT_EQ(pixel(out, &info, 3, 3), cv::Vec4b(5, 5, 5, 255));
  gst_buffer_unref(out);
}

TEST(RiceOverlay, WithoutTheChainUpstreamIsAnErrorSayingWhatToAdd) {
  RunResult r =
      run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! riceoverlay ! fakesink");
  EXPECT_NE(r.error.find("ricesegment"), std::string::npos) << r.error;
}

TEST(RiceOverlay, RefusesColourInput) {
  RunResult r =
      run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=RGB,width=64,height=48 ! riceoverlay ! fakesink");
  EXPECT_NE(r.error, "");
}

TEST(RiceOverlay, PropertiesHaveRangesAndRoundTrip) {
  GstElement* e = gst_element_factory_make("riceoverlay", nullptr);
  ASSERT_NE(e, nullptr);
  GParamSpec* p = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "line-width");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(G_PARAM_SPEC_UINT(p)->minimum, 1u);
  EXPECT_EQ(G_PARAM_SPEC_UINT(p)->maximum, 32u);
  EXPECT_EQ(G_PARAM_SPEC_UINT(p)->default_value, 2u);
  for (const char* name : {"colour-head", "colour-broken", "colour-touching", "colour-clump", "colour-edge",
                           "colour-dust", "colour-length-line"}) {
    GParamSpec* c = g_object_class_find_property(G_OBJECT_GET_CLASS(e), name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(G_PARAM_SPEC_UINT(c)->maximum, 0xFFFFFFu) << name;
  }
  g_object_set(e, "colour-edge", 0x123456u, "line-width", 5u, nullptr);
  guint colour = 0, width = 0;
  g_object_get(e, "colour-edge", &colour, "line-width", &width, nullptr);
  EXPECT_EQ(colour, 0x123456u);
  EXPECT_EQ(width, 5u);
  gst_object_unref(e);
}
