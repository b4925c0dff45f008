// ricelength: millimetre measures of drawn kernels.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
}  // namespace

TEST(RiceLength, MeasuresAnEllipseKernelInMillimetres) {
  // A 6.6 x 2.0 mm ellipse at 12 px/mm, at 30 degrees. The rasterised ellipse's
  // extent is within about a pixel (0.08 mm) of the drawn axes.
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {6.6 * 12, 2.0 * 12}, 30}});
  GstBuffer* out = run_chain("ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength", img);
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 1u);
  const RiceObject& o = f->objects[0];
  ASSERT_EQ(o.status, RICE_OBJECT_STATUS_SINGLE);
  EXPECT_NEAR(o.length_mm, 6.6, 0.1);
  EXPECT_NEAR(o.width_mm, 2.0, 0.1);
  EXPECT_NEAR(o.area_mm2, M_PI / 4 * 6.6 * 2.0, 0.05 * M_PI / 4 * 6.6 * 2.0);
  // The length line runs at the kernel's angle.
  const double angle_deg = std::atan2(o.length_y1 - o.length_y0, o.length_x1 - o.length_x0) * 180 / M_PI;
  EXPECT_NEAR(std::fmod(angle_deg + 360.0, 180.0), 30.0, 3.0);  // either way along the line
  EXPECT_DOUBLE_EQ(f->pixels_per_mm, 12.0);
  EXPECT_TRUE(f->stages & RICE_STAGE_LENGTH);
  // The region-of-interest metas are riceclassify's to write, once (test_riceclassify).
  EXPECT_EQ(gst_buffer_get_video_region_of_interest_meta_id(out, 0), nullptr);
  gst_buffer_unref(out);
}

TEST(RiceLength, ScaleDividesTheLength) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {79, 24}, 0}});
  // The scale ricecalib attaches reaches ricelength; at 6 px/mm the same pixels are a kernel twice as long
  // (with the area and size limits opened for it).
  GstBuffer* a = run_chain("ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength", img);
  GstBuffer* b = run_chain(
      "ricecalib pixels-per-mm=6 ! ricesegment clump-area-mm2=100 ! ricesingles limits=fixed max-length-mm=20 "
      "max-width-mm=10 ! ricelength",
      img);
  EXPECT_NEAR(frame_of(b)->objects[0].length_mm, 2.0 * frame_of(a)->objects[0].length_mm, 1e-9);
  gst_buffer_unref(a);
  gst_buffer_unref(b);
}

TEST(RiceLength, OnlySinglesAreMeasured) {
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 100}, {79, 24}, 0}, {{200, 122}, {79, 24}, 0}});
  GstBuffer* out = run_chain("ricesegment clump-area-mm2=27.8 ! ricesingles ! ricelength", img);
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

namespace {
// A dark frame with one bright 72 x 24 pixel rectangle: 6 x 2 mm at 12 px/mm.
cv::Mat rectangle_frame() {
  cv::Mat img(200, 300, CV_8UC1, cv::Scalar(15));
  cv::rectangle(img, cv::Rect(100, 80, 72, 24), cv::Scalar(200), cv::FILLED);
  return img;
}

double measured_length(const std::string& length_properties) {
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength " + length_properties, rectangle_frame());
  const RiceFrame* f = frame_of(out);
  EXPECT_EQ(f->n_objects, 1u);
  const double length = f->n_objects ? f->objects[0].length_mm : NAN;
  gst_buffer_unref(out);
  return length;
}
}  // namespace

TEST(RiceLength, DefinitionPropertyIsARegisteredEnumDefaultingToRotatingCalipers) {
  GstElement* e = gst_element_factory_make("ricelength", nullptr);
  ASSERT_NE(e, nullptr);
  GParamSpec* spec = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "definition");
  ASSERT_NE(spec, nullptr);
  ASSERT_TRUE(G_IS_PARAM_SPEC_ENUM(spec));
  GEnumClass* enum_class = G_PARAM_SPEC_ENUM(spec)->enum_class;
  EXPECT_EQ(enum_class->n_values, 7u);
  const GEnumValue* def = g_enum_get_value(enum_class, G_PARAM_SPEC_ENUM(spec)->default_value);
  ASSERT_NE(def, nullptr);
  EXPECT_STREQ(def->value_nick, "rotating-calipers");  // docs/length.md: why not the thesis's PPA
  for (const char* nick : {"principal-axis", "longest-chord", "longest-centroid-chord", "parallel-principal-axis",
                           "bounding-box", "minimum-bounding-box"})
    EXPECT_NE(g_enum_get_value_by_nick(enum_class, nick), nullptr) << nick;
  gst_object_unref(e);
}

TEST(RiceLength, DefinitionChoosesTheLength) {
  // The union of the pixel squares is a 72 x 24 rectangle: 6 mm along its
  // axis and its box, sqrt(72^2 + 24^2) / 12 mm across the Feret diagonal.
  EXPECT_NEAR(measured_length("boundary=pixel-squares definition=parallel-principal-axis"), 6.0, 1e-9);
  EXPECT_NEAR(measured_length("boundary=pixel-squares definition=bounding-box"), 6.0, 1e-9);
  EXPECT_NEAR(measured_length("boundary=pixel-squares definition=rotating-calipers"), std::hypot(72.0, 24.0) / 12.0,
              1e-5);
  EXPECT_NEAR(measured_length("boundary=pixel-squares definition=principal-axis"), 2.0 * 6.0 / std::sqrt(3.0), 1e-9);
}

TEST(RiceLength, SubpixelBoundaryIsTheDefaultAndFindsAStepEdgeAtThePixelBorder) {
  // A step from 15 to 200 crosses half contrast exactly between the last
  // bright and the first dark pixel: the edge is the rectangle's outline, 6 x 2 mm.
  EXPECT_NEAR(measured_length("definition=parallel-principal-axis"), 6.0, 0.01);
  EXPECT_NEAR(measured_length("definition=bounding-box"), 6.0, 0.01);
  // The default Feret length runs corner to corner. The grey-level edge cuts
  // each right-angle corner, and the default restore_corners moves it back to
  // where the straight sides meet. Those sides lie on the pixel border, so
  // they meet at the rectangle's own corners: the length is its diagonal.
  EXPECT_NEAR(measured_length(""), std::hypot(6.0, 2.0), 0.01);
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength", rectangle_frame());
  EXPECT_NEAR(frame_of(out)->objects[0].width_mm, 2.0, 0.01);
  EXPECT_NEAR(frame_of(out)->objects[0].perimeter_mm, 16.0, 0.1);
  EXPECT_EQ(frame_of(out)->calibration_method, (guint32)RICE_CALIBRATION_UNIFORM);
  gst_buffer_unref(out);
}

TEST(RiceLength, PerimeterOfSinglesNaNForOthers) {
  // 2 (71 + 23) axial steps, 4 turns, plus pi (lib/length/perimeter.h), over 12 px/mm.
  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength boundary=pixel-squares", rectangle_frame());
  EXPECT_NEAR(frame_of(out)->objects[0].perimeter_mm, (0.980 * 188 - 0.091 * 4 + M_PI) / 12.0, 1e-9);
  gst_buffer_unref(out);
  out = run_chain("ricesegment ! ricesingles limits=fixed max-width-mm=1 ! ricelength", rectangle_frame());
  EXPECT_EQ(frame_of(out)->objects[0].status, RICE_OBJECT_STATUS_TOUCHING);
  EXPECT_TRUE(std::isnan(frame_of(out)->objects[0].perimeter_mm));
  gst_buffer_unref(out);
}

TEST(RiceLength, UnknownDefinitionIsRefused) {
  RunResult r = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesegment ! ricesingles ! "
      "ricelength definition=feret ! fakesink");
  EXPECT_NE(r.error, "");
}

TEST(RiceLength, SixteenBitFramesMeasureAsTheirEightBitOriginals) {
  // The same kernel as GRAY16_LE (each level times 257, the full 16-bit range):
  // the sub-pixel edge is found in the 16-bit levels, at the same place.
  const cv::Mat img8 = draw_ellipses(400, 300, {{{200, 150}, {6.6 * 12, 2.0 * 12}, 30}});
  cv::Mat img16;
  img8.convertTo(img16, CV_16U, 257.0);
  GstBuffer* a = run_chain("ricesegment ! ricesingles ! ricelength", img8);
  GstBuffer* b = run_chain("ricesegment ! ricesingles ! ricelength", img16);
  ASSERT_EQ(frame_of(a)->n_objects, 1u);
  ASSERT_EQ(frame_of(b)->n_objects, 1u);
  EXPECT_NEAR(frame_of(b)->objects[0].length_mm, frame_of(a)->objects[0].length_mm, 1e-6);
  EXPECT_NEAR(frame_of(b)->objects[0].width_mm, frame_of(a)->objects[0].width_mm, 1e-6);
  gst_buffer_unref(a);
  gst_buffer_unref(b);
}
