// ricesegment in a GstHarness: objects in the meta, strides, empty and
// degenerate frames, refused formats.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
struct Harness {
  GstHarness* h;
  Harness(const char* desc, int width, int height) : h(gst_harness_new_parse(desc)) {
    gst_harness_set_src_caps_str(h, gray8_caps(width, height).c_str());
  }
  ~Harness() { gst_harness_teardown(h); }
  GstBuffer* run(const cv::Mat& img) {
    EXPECT_EQ(gst_harness_push(h, buffer_from_mat(img)), GST_FLOW_OK);
    return gst_harness_pull(h);
  }
};

const std::vector<Ellipse> kFiveKernels = {
    {{100, 100}, {79, 24}, 0}, {{300, 120}, {79, 24}, 30}, {{500, 300}, {79, 24}, 90},
    {{200, 350}, {50, 24}, 45}, {{420, 420}, {79, 24}, 135}};
}  // namespace

TEST(RiceSegment, FindsEachKernelWithItsCentroidAndArea) {
  Harness t("ricesegment", 640, 480);
  GstBuffer* out = t.run(draw_ellipses(640, 480, kFiveKernels));
  const RiceFrame* f = frame_of(out);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->version, (guint32)RICE_FRAME_VERSION);
  EXPECT_EQ(f->width, 640);
  EXPECT_EQ(f->height, 480);
  ASSERT_EQ(f->n_objects, kFiveKernels.size());
  for (const Ellipse& e : kFiveKernels) {
    bool found = false;
    for (guint i = 0; i < f->n_objects; ++i) {
      const RiceObject& o = f->objects[i];
      if (std::hypot(o.centroid_x - e.centre.x, o.centroid_y - e.centre.y) < 1.0) {
        found = true;
        const double analytic = M_PI / 4 * e.axes.width * e.axes.height;
        EXPECT_NEAR(o.area_px, analytic, 0.05 * analytic);
        EXPECT_EQ(o.status, RICE_OBJECT_STATUS_UNKNOWN);  // for ricesingles to decide
        EXPECT_EQ(o.touches_edge, 0);
        EXPECT_GT(o.contour_length, 50u);
      }
    }
    EXPECT_TRUE(found) << "no object at " << e.centre;
  }
  gst_buffer_unref(out);
}

TEST(RiceSegment, FrameIndexCountsBuffers) {
  Harness t("ricesegment", 64, 48);
  for (guint64 i = 0; i < 3; ++i) {
    GstBuffer* out = t.run(cv::Mat(48, 64, CV_8UC1, cv::Scalar(10)));
    EXPECT_EQ(frame_of(out)->frame_index, i);
    gst_buffer_unref(out);
  }
}

TEST(RiceSegment, HonoursTheStrideOfOddWidths) {
  // 1361 is not a multiple of 4: rows are padded (with 0xA5, bright) in the buffer.
  Harness t("ricesegment", 1361, 101);
  GstBuffer* out = t.run(draw_ellipses(1361, 101, {{{1300, 50}, {79, 24}, 10}, {{60, 50}, {79, 24}, 0}}));
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 2u);
  for (guint i = 0; i < 2; ++i) EXPECT_EQ(f->objects[i].touches_edge, 0);
  gst_buffer_unref(out);
}

TEST(RiceSegment, EmptyFrameYieldsNoObject) {
  cv::Mat noise(480, 640, CV_8UC1);
  cv::randn(noise, 15, 3);
  Harness t("ricesegment", 640, 480);
  GstBuffer* out = t.run(noise);
  EXPECT_EQ(frame_of(out)->n_objects, 0u);
  gst_buffer_unref(out);
}

TEST(RiceSegment, DegenerateFramesDoNotCrash) {
  {
    Harness t("ricesegment", 1, 1);
    GstBuffer* out = t.run(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)));
    EXPECT_LE(frame_of(out)->n_objects, 1u);
    gst_buffer_unref(out);
  }
  {
    Harness t("ricesegment", 320, 240);
    GstBuffer* out = t.run(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)));
    EXPECT_EQ(frame_of(out)->n_objects, 0u);
    gst_buffer_unref(out);
  }
  {
    // All white: at most one object, and it touches the edge.
    Harness t("ricesegment ! ricesingles", 320, 240);
    GstBuffer* out = t.run(cv::Mat(240, 320, CV_8UC1, cv::Scalar(255)));
    const RiceFrame* f = frame_of(out);
    for (guint i = 0; i < f->n_objects; ++i) EXPECT_EQ(f->objects[i].status, RICE_OBJECT_STATUS_EDGE);
    gst_buffer_unref(out);
  }
}

TEST(RiceSegment, OneHugeClumpIsFlagged) {
  Harness t("ricesegment ! ricesingles", 640, 480);
  GstBuffer* out = t.run(draw_ellipses(640, 480, {{{320, 240}, {500, 300}, 0}}));
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 1u);
  EXPECT_EQ(f->objects[0].status, RICE_OBJECT_STATUS_CLUMP);
  gst_buffer_unref(out);
}

TEST(RiceSegment, DustIsFlagged) {
  cv::Mat img = draw_ellipses(640, 480, kFiveKernels);
  cv::rectangle(img, cv::Rect(600, 20, 5, 5), cv::Scalar(200), cv::FILLED);  // 25 px < 100 px
  Harness t("ricesegment ! ricesingles", 640, 480);
  GstBuffer* out = t.run(img);
  const RiceFrame* f = frame_of(out);
  EXPECT_EQ(count_status(f, RICE_OBJECT_STATUS_DUST), 1u);
  EXPECT_EQ(count_status(f, RICE_OBJECT_STATUS_SINGLE), 5u);
  gst_buffer_unref(out);
}

// GRAY16_LE (Mono12 in a 16-bit container, and low contrast high in the
// Mono16 range): the same kernels as in GRAY8, odd width for the stride.
TEST(RiceSegment, FindsEachKernelInGray16Frames) {
  const cv::Mat gray8 = draw_ellipses(641, 480, kFiveKernels);
  cv::Mat mono12, mono16_low_contrast;
  gray8.convertTo(mono12, CV_16U, 4095.0 / 255.0);
  gray8.convertTo(mono16_low_contrast, CV_16U, 100.0 / 185.0, 40000.0);  // levels 100 counts apart
  for (const cv::Mat* frame : {&mono12, &mono16_low_contrast}) {
    GstHarness* h = gst_harness_new_parse("ricesegment");
    gst_harness_set_src_caps_str(h, gray16_caps(641, 480).c_str());
    ASSERT_EQ(gst_harness_push(h, buffer_from_mat(*frame)), GST_FLOW_OK);
    GstBuffer* out = gst_harness_pull(h);
    const RiceFrame* f = frame_of(out);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->width, 641);
    ASSERT_EQ(f->n_objects, kFiveKernels.size());
    for (const Ellipse& e : kFiveKernels) {
      bool found = false;
      for (guint i = 0; i < f->n_objects; ++i) {
        const RiceObject& o = f->objects[i];
        if (std::hypot(o.centroid_x - e.centre.x, o.centroid_y - e.centre.y) < 1.0) {
          found = true;
          const double analytic = M_PI / 4 * e.axes.width * e.axes.height;
          EXPECT_NEAR(o.area_px, analytic, 0.05 * analytic);
        }
      }
      EXPECT_TRUE(found) << "no object at " << e.centre;
    }
    gst_buffer_unref(out);
    gst_harness_teardown(h);
  }
}

TEST(RiceSegment, EmptyGray16FrameYieldsNoObject) {
  cv::Mat noise(480, 640, CV_16UC1);
  cv::randn(noise, 224, 32);  // Mono12 sensor noise
  GstHarness* h = gst_harness_new_parse("ricesegment");
  gst_harness_set_src_caps_str(h, gray16_caps(640, 480).c_str());
  ASSERT_EQ(gst_harness_push(h, buffer_from_mat(noise)), GST_FLOW_OK);
  GstBuffer* out = gst_harness_pull(h);
  ASSERT_NE(frame_of(out), nullptr);
  EXPECT_EQ(frame_of(out)->n_objects, 0u);
  gst_buffer_unref(out);
  gst_harness_teardown(h);
}

TEST(RiceSegment, RefusesColourAtNegotiationWithAMessageNamingGray8) {
  // Caps that arrive at run time (as from a camera or decoder): the element
  // stops the stream with an error that names the format it accepts.
  GstElement* pipeline = gst_parse_launch("appsrc name=src format=time ! ricesegment ! fakesink", nullptr);
  ASSERT_NE(pipeline, nullptr);
  GstElement* src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  GstCaps* rgb = gst_caps_from_string("video/x-raw,format=RGB,width=64,height=48,framerate=20/1");
  g_object_set(src, "caps", rgb, nullptr);
  gst_caps_unref(rgb);
  GstFlowReturn ret;
  g_signal_emit_by_name(src, "push-buffer", gst_buffer_new_allocate(nullptr, 64 * 48 * 3, nullptr), &ret);
  GstBus* bus = gst_element_get_bus(pipeline);
  GstMessage* msg = gst_bus_timed_pop_filtered(bus, 10 * GST_SECOND, GST_MESSAGE_ERROR);
  ASSERT_NE(msg, nullptr);
  GError* err = nullptr;
  gst_message_parse_error(msg, &err, nullptr);
  EXPECT_NE(std::string(err->message).find("format=GRAY8"), std::string::npos) << err->message;
  EXPECT_NE(std::string(err->message).find("format=GRAY16_LE"), std::string::npos) << err->message;
  EXPECT_NE(std::string(err->message).find("RGB"), std::string::npos) << err->message;
  g_error_free(err);
  gst_message_unref(msg);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(src);
  gst_object_unref(pipeline);
}

TEST(RiceSegment, RefusesColourCapsInALaunchLineWithTheMessageNamingBothFormats) {
  // Fixed colour caps in a launch line link (rice_element_extend_unfiltered_caps_answer)
  // and are refused by the caps event with our message, not GStreamer's
  // "can't handle caps"; also further down a longer chain.
  for (const char* line :
       {"videotestsrc num-buffers=1 ! video/x-raw,format=RGB,width=64,height=48 ! ricesegment ! fakesink",
        "videotestsrc num-buffers=1 ! video/x-raw,format=I420,width=64,height=48 ! ricesegment ! ricesingles ! "
        "ricelength ! riceclassify ! ricebatch ! fakesink"}) {
    RunResult r = run_pipeline(line);
    EXPECT_NE(r.error.find("format=GRAY8"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("format=GRAY16_LE"), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find("can't handle caps"), std::string::npos) << r.error;
  }
}

TEST(RiceSegment, NegotiatesGrayThroughConvertersOnEitherSide) {
  // The broadened answer to unfiltered caps queries must not make converters
  // pass colour through: videoconvert before the chain converts to GRAY8, and
  // after it converts from the grey the chain passes on.
  for (const char* line :
       {"videotestsrc num-buffers=2 ! video/x-raw,format=RGB,width=64,height=48 ! videoconvert ! ricesegment ! "
        "ricesingles ! fakesink",
        "videotestsrc num-buffers=2 ! video/x-raw,width=64,height=48 ! ricesegment ! videoconvert ! "
        "video/x-raw,format=I420 ! fakesink",
        "videotestsrc num-buffers=2 ! video/x-raw,format=GRAY16_LE,width=64,height=48 ! ricesegment ! ricesingles ! "
        "ricelength ! riceclassify ! ricebatch ! riceoverlay ! videoconvert ! fakesink"}) {
    RunResult r = run_pipeline(line);
    EXPECT_EQ(r.error, "") << line;
  }
}

TEST(RiceSegment, ConvertsThroughVideoconvert) {
  RunResult r = run_pipeline(
      "videotestsrc num-buffers=2 ! video/x-raw,format=RGB,width=64,height=48 ! videoconvert ! ricesegment ! fakesink");
  EXPECT_EQ(r.error, "");
}

TEST(RiceSegment, RefusesNonsenseProperties) {
  GstElement* e = gst_element_factory_make("ricesegment", nullptr);
  ASSERT_NE(e, nullptr);
  g_object_set(e, "smooth-kernel", 4, nullptr);  // even: refused with a warning
  gint k = 0;
  g_object_get(e, "smooth-kernel", &k, nullptr);
  EXPECT_EQ(k, 7);
  gst_object_unref(e);
}

// Every method of the method property (thesis §2.3 / §3.3) on the same frames.
class RiceSegmentMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(RiceSegmentMethod, FindsEachDrawnKernel) {
  const std::string desc = std::string("ricesegment method=") + GetParam();
  Harness t(desc.c_str(), 640, 480);
  GstBuffer* out = t.run(draw_ellipses(640, 480, kFiveKernels));
  const RiceFrame* f = frame_of(out);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->n_objects, kFiveKernels.size()) << GetParam();
  for (const Ellipse& e : kFiveKernels) {
    bool found = false;
    for (guint i = 0; i < f->n_objects; ++i) {
      const RiceObject& o = f->objects[i];
      // Edge methods fill up to a pixel outside the drawn edge: within 2 px of the centre, area within 25 %.
      const double analytic = M_PI / 4 * e.axes.width * e.axes.height;
      if (std::hypot(o.centroid_x - e.centre.x, o.centroid_y - e.centre.y) < 2.0 &&
          std::fabs(o.area_px - analytic) < 0.25 * analytic)
        found = true;
    }
    EXPECT_TRUE(found) << GetParam() << ": no object at " << e.centre;
  }
  gst_buffer_unref(out);
}

TEST_P(RiceSegmentMethod, EmptyFrameYieldsNoObject) {
  const std::string desc = std::string("ricesegment method=") + GetParam();
  cv::Mat noise(480, 640, CV_8UC1);
  cv::randn(noise, 15, 3);
  for (const cv::Mat& frame : {noise, cv::Mat(480, 640, CV_8UC1, cv::Scalar(15)),
                               cv::Mat(480, 640, CV_8UC1, cv::Scalar(255))}) {
    Harness t(desc.c_str(), 640, 480);
    GstBuffer* out = t.run(frame);
    EXPECT_EQ(frame_of(out)->n_objects, 0u) << GetParam();
    gst_buffer_unref(out);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, RiceSegmentMethod,
                         ::testing::Values("naive", "globalhist", "minerror", "hybridhist", "smoothhybridhist",
                                           "localvar", "localvarratio", "log", "canny"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

TEST(RiceSegment, MethodIsAnEnumDefaultingToSmoothHybridHist) {
  GstElement* e = gst_element_factory_make("ricesegment", nullptr);
  ASSERT_NE(e, nullptr);
  GParamSpec* spec = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "method");
  ASSERT_NE(spec, nullptr);
  ASSERT_TRUE(G_IS_PARAM_SPEC_ENUM(spec));
  GEnumClass* enum_class = G_PARAM_SPEC_ENUM(spec)->enum_class;
  EXPECT_EQ(enum_class->n_values, 9u);
  GEnumValue* def = g_enum_get_value(enum_class, G_PARAM_SPEC_ENUM(spec)->default_value);
  ASSERT_NE(def, nullptr);
  EXPECT_STREQ(def->value_nick, "smoothhybridhist");
  gst_util_set_object_arg(G_OBJECT(e), "method", "canny");
  gint m = -1;
  g_object_get(e, "method", &m, nullptr);
  EXPECT_STREQ(g_enum_get_value(enum_class, m)->value_nick, "canny");
  gst_object_unref(e);
}

TEST(RiceSegment, RefusesAnEvenWindowAndCannyLowAboveHigh) {
  GstElement* e = gst_element_factory_make("ricesegment", nullptr);
  ASSERT_NE(e, nullptr);
  g_object_set(e, "window", 50, nullptr);
  gint w = 0;
  g_object_get(e, "window", &w, nullptr);
  EXPECT_EQ(w, 51);
  g_object_set(e, "canny-low", 150.0, nullptr);  // above canny-high = 100: refused
  gdouble low = 0;
  g_object_get(e, "canny-low", &low, nullptr);
  EXPECT_EQ(low, 50.0);
  gst_object_unref(e);
}

TEST(RiceSegment, AnUnknownMethodFailsToParse) {
  RunResult r = run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8 ! ricesegment method=otsu ! fakesink");
  EXPECT_NE(r.error, "");
}
