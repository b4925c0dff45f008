// ricecalib: fitting from a rendered target, writing and loading the file,
// attaching the calibration, and refusing what it cannot use.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <glib/gstdio.h>
#include <opencv2/imgproc.hpp>

#include "calib/calibration_file.h"
#include "calib/prm_model.h"
#include "gst_test_support.h"
#include "meta/rice-calibration-meta.h"
#include "sim/chute_sim.h"
#include "sim/target_render.h"

using namespace rice_test;

namespace {

std::string temp_path(const char* name) {
  return std::string(g_get_tmp_dir()) + "/ricecalib-" + std::to_string(getpid()) + "-" + name;
}

// The plugin's calibration meta, looked up by its API name (the test does not link the plugin).
const rice::Calibration* calibration_of(GstBuffer* buffer) {
  const GType api = g_type_from_name(RICE_CALIBRATION_META_API_NAME);
  const auto* m = api ? (const RiceCalibrationMeta*)gst_buffer_get_meta(buffer, api) : nullptr;
  return m ? m->calibration : nullptr;
}

bool file_exists(const std::string& path) { return g_file_test(path.c_str(), G_FILE_TEST_EXISTS); }

// A target as the thesis's 8 mm lens sees it (lib/sim/lens_model.h preset).
cv::Mat distorted_target(double rotation_deg, uint64_t seed) {
  rice::sim::TargetRenderParams p;
  p.lens = rice::sim::lens_preset("8mm");
  p.rotation_deg = rotation_deg;
  return rice::sim::render_target(p, seed).image;
}

struct HarnessRun {
  GstFlowReturn flow = GST_FLOW_OK;
  std::vector<GstStructure*> messages;  // element messages, owned
  std::string error;
  ~HarnessRun() {
    for (GstStructure* s : messages) gst_structure_free(s);
  }
};

// Pushes frames through "ricecalib <properties>" in a harness with a bus;
// collects the element messages and the first error.
void run_calib(const std::string& properties, const std::vector<cv::Mat>& frames, HarnessRun& run,
               bool send_eos = true) {
  GstHarness* h = gst_harness_new_parse(("ricecalib " + properties).c_str());
  GstBus* bus = gst_bus_new();
  gst_element_set_bus(h->element, bus);
  gst_harness_set_src_caps_str(h, (frames[0].type() == CV_16UC1 ? gray16_caps(frames[0].cols, frames[0].rows)
                                                                 : gray8_caps(frames[0].cols, frames[0].rows))
                                      .c_str());
  for (size_t i = 0; i < frames.size() && run.flow == GST_FLOW_OK; ++i) {
    run.flow = gst_harness_push(h, buffer_from_mat(frames[i], i * GST_SECOND / 20));
    while (GstBuffer* out = gst_harness_try_pull(h)) gst_buffer_unref(out);
  }
  if (send_eos && run.flow == GST_FLOW_OK) gst_harness_push_event(h, gst_event_new_eos());
  while (GstMessage* m = gst_bus_pop(bus)) {
    if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ELEMENT)
      run.messages.push_back(gst_structure_copy(gst_message_get_structure(m)));
    if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR && run.error.empty()) {
      GError* err = nullptr;
      gst_message_parse_error(m, &err, nullptr);
      run.error = err->message;
      g_error_free(err);
    }
    gst_message_unref(m);
  }
  gst_element_set_bus(h->element, nullptr);
  gst_object_unref(bus);
  gst_harness_teardown(h);
}

double get_double(const GstStructure* s, const char* field) {
  double v = -1;
  EXPECT_TRUE(gst_structure_get_double(s, field, &v)) << field;
  return v;
}

}  // namespace

TEST(RiceCalib, CalibratesFromADistortedTargetAndEndsTheStream) {
  const std::string file = temp_path("fit.yaml");
  HarnessRun run;
  run_calib("mode=calibrate method=prm calibration-file=" + file, {distorted_target(0.0, 1)}, run, false);
  EXPECT_EQ(run.flow, GST_FLOW_EOS);
  EXPECT_EQ(run.error, "");
  ASSERT_TRUE(file_exists(file));
  ASSERT_EQ(run.messages.size(), 1u);
  const GstStructure* s = run.messages[0];
  EXPECT_TRUE(gst_structure_has_name(s, "rice-calibration"));
  EXPECT_STREQ(gst_structure_get_string(s, "method"), "prm");
  int width = 0, height = 0;
  ASSERT_TRUE(gst_structure_get_int(s, "width", &width) && gst_structure_get_int(s, "height", &height));
  EXPECT_EQ(width, 1360);
  EXPECT_EQ(height, 1024);
  guint dots = 0;
  ASSERT_TRUE(gst_structure_get_uint(s, "dots", &dots));
  EXPECT_GT(dots, 2000u);  // a 113 x 85 mm view at 2 mm pitch holds about 56 x 42 dots
  // The 8 mm lens: well over 150 um before (issue #4), PRM well under 15 um after, on the fitted image.
  EXPECT_GT(get_double(s, "eps-sigma-um-before"), 150.0);
  EXPECT_LT(get_double(s, "eps-sigma-um-after"), 15.0);
  EXPECT_LT(std::abs(get_double(s, "eps-mu-um-after")), 3.0);
  EXPECT_TRUE(gst_structure_has_field(s, "eps-sigma-um-after-diagonal"));
  EXPECT_TRUE(gst_structure_has_field(s, "running-time"));
  // The file is the library's: it reads back as a PRM for this frame size.
  const rice::Calibration c = rice::read_calibration_file(file);
  EXPECT_EQ(c.method(), rice::CalibrationMethod::prm);
  EXPECT_EQ(c.image_size(), cv::Size(1360, 1024));
  g_remove(file.c_str());
}

TEST(RiceCalib, RiceInsteadOfATargetWritesNothingAndSaysWhatItFound) {
  const std::string file = temp_path("rice.yaml");
  rice::sim::SimParams p;
  p.coverage = 0.05;
  rice::sim::ChuteSimulator sim(p, 7);
  HarnessRun run;
  run_calib("mode=calibrate calibration-file=" + file, {sim.next_frame().image, sim.next_frame().image}, run);
  EXPECT_FALSE(file_exists(file));
  EXPECT_NE(run.error.find("No usable calibration target in 2 frame"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("dots"), std::string::npos) << run.error;  // the detector's account of what it saw
}

TEST(RiceCalib, AppliesTheFileToEveryBuffer) {
  const std::string file = temp_path("apply.yaml");
  HarnessRun fit;
  run_calib("mode=calibrate calibration-file=" + file, {distorted_target(0.0, 2)}, fit, false);
  ASSERT_TRUE(file_exists(file));

  GstHarness* h = gst_harness_new_parse(("ricecalib calibration-file=" + file).c_str());
  gst_harness_set_src_caps_str(h, gray8_caps(1360, 1024).c_str());
  const cv::Mat frame(1024, 1360, CV_8UC1, cv::Scalar(20));
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(gst_harness_push(h, buffer_from_mat(frame, i)), GST_FLOW_OK);
    GstBuffer* out = gst_harness_pull(h);
    const rice::Calibration* c = calibration_of(out);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->method(), rice::CalibrationMethod::prm);
    // Near the centre the 8 mm preset's scale is its nominal 12 px/mm to within the barrel's few per cent.
    EXPECT_NEAR(c->pixels_per_mm_at({680, 512}), 12.0, 0.6);
    gst_buffer_unref(out);
  }
  gst_harness_teardown(h);
  g_remove(file.c_str());
}

TEST(RiceCalib, RefusesFramesOfAnotherSize) {
  const std::string file = temp_path("size.yaml");
  HarnessRun fit;
  run_calib("mode=calibrate calibration-file=" + file, {distorted_target(0.0, 3)}, fit, false);
  ASSERT_TRUE(file_exists(file));
  HarnessRun run;
  run_calib("calibration-file=" + file, {cv::Mat(480, 640, CV_8UC1, cv::Scalar(20))}, run);
  EXPECT_NE(run.flow, GST_FLOW_OK);  // refused at the caps, before the first frame
  EXPECT_NE(run.error.find("1360x1024"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("640x480"), std::string::npos) << run.error;
  g_remove(file.c_str());
}

TEST(RiceCalib, RefusesAMissingOrCorruptFileAtStart) {
  RunResult missing = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! "
      "ricecalib calibration-file=/nonexistent/chute.yaml ! fakesink");
  EXPECT_NE(missing.error.find("calibration-file"), std::string::npos) << missing.error;

  const std::string corrupt = temp_path("corrupt.yaml");
  std::ofstream(corrupt) << "this is not a calibration\n";
  RunResult bad = run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! "
                               "ricecalib calibration-file=" +
                               corrupt + " ! fakesink");
  EXPECT_NE(bad.error.find("calibration"), std::string::npos) << bad.error;
  g_remove(corrupt.c_str());

  RunResult none = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricecalib mode=calibrate ! "
      "fakesink");
  EXPECT_NE(none.error.find("needs calibration-file"), std::string::npos) << none.error;
}

TEST(RiceCalib, PixelsPerMmAttachesThatUniformScaleToEveryBuffer) {
  GstHarness* h = gst_harness_new_parse("ricecalib pixels-per-mm=15");
  gst_harness_set_src_caps_str(h, gray8_caps(320, 240).c_str());
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(20));
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(gst_harness_push(h, buffer_from_mat(frame, i)), GST_FLOW_OK);
    GstBuffer* out = gst_harness_pull(h);
    const rice::Calibration* c = calibration_of(out);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->method(), rice::CalibrationMethod::uniform);
    EXPECT_NEAR(c->pixels_per_mm_at({0, 0}), 15.0, 1e-9);
    EXPECT_NEAR(c->pixels_per_mm_at({300, 200}), 15.0, 1e-9);
    EXPECT_NEAR(c->to_mm({30, 45}).x, 2.0, 1e-12);
    gst_buffer_unref(out);
  }
  gst_harness_teardown(h);
}

TEST(RiceCalib, BothPixelsPerMmAndAFileIsAnErrorNamingBoth) {
  const std::string file = temp_path("both.yaml");
  rice::write_calibration_file(file, rice::Calibration::uniform(10.0));
  RunResult both = run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! "
                                "ricecalib pixels-per-mm=15 calibration-file=" +
                                file + " ! fakesink");
  EXPECT_NE(both.error.find("pixels-per-mm"), std::string::npos) << both.error;
  EXPECT_NE(both.error.find("calibration-file"), std::string::npos) << both.error;
  g_remove(file.c_str());
}

// The scale is set once, at the head of the chain, and reaches every element:
// a kernel drawn 90 px long is 6.0 mm at 15 px/mm and 7.5 mm at 12 px/mm
// (no ricecalib: the default, with one warning naming ricecalib).
TEST(RiceCalib, TheScaleReachesEveryElementAndItsAbsenceIsOneWarning) {
  const std::string src = "videotestsrc num-buffers=1 pattern=black ! video/x-raw,format=GRAY8,width=64,height=48";
  RunResult without = run_pipeline(src + " ! ricesegment ! ricesingles ! ricelength ! riceclassify ! fakesink");
  EXPECT_EQ(without.error, "");
  ASSERT_EQ(without.warnings.size(), 1u);
  EXPECT_NE(without.warnings[0].find("ricecalib"), std::string::npos) << without.warnings[0];
  EXPECT_NE(without.warnings[0].find("12"), std::string::npos) << without.warnings[0];
  RunResult with = run_pipeline(src + " ! ricecalib pixels-per-mm=15 ! ricesegment ! ricesingles ! ricelength ! "
                                      "riceclassify ! fakesink");
  EXPECT_EQ(with.error, "");
  EXPECT_TRUE(with.warnings.empty()) << with.warnings[0];

  const cv::Mat img = draw_ellipses(300, 200, {{{150, 100}, {90, 26}, 0}});
  GstBuffer* at15 = run_chain("ricecalib pixels-per-mm=15 ! ricesegment ! ricesingles ! ricelength", img);
  GstBuffer* at12 = run_chain("ricesegment ! ricesingles ! ricelength", img);
  ASSERT_EQ(frame_of(at15)->n_objects, 1u);
  ASSERT_EQ(frame_of(at12)->n_objects, 1u);
  EXPECT_NEAR(frame_of(at15)->objects[0].length_mm, 90.0 / 15.0, 0.1);
  EXPECT_NEAR(frame_of(at12)->objects[0].length_mm, 90.0 / 12.0, 0.1);
  EXPECT_NEAR(frame_of(at15)->objects[0].length_mm * 15.0, frame_of(at12)->objects[0].length_mm * 12.0, 1e-6);
  EXPECT_DOUBLE_EQ(frame_of(at15)->pixels_per_mm, 15.0);
  EXPECT_DOUBLE_EQ(frame_of(at12)->pixels_per_mm, 12.0);
  gst_buffer_unref(at15);
  gst_buffer_unref(at12);
}

TEST(RiceCalib, SixteenBitTargetsCalibrateToo) {
  const std::string file = temp_path("mono16.yaml");
  rice::sim::TargetRenderParams p;
  p.lens = rice::sim::lens_preset("8mm");
  p.bit_depth = 16;
  HarnessRun run;
  run_calib("mode=calibrate calibration-file=" + file, {rice::sim::render_target(p, 4).image}, run, false);
  EXPECT_EQ(run.flow, GST_FLOW_EOS);
  EXPECT_TRUE(file_exists(file)) << run.error;
  g_remove(file.c_str());
}

TEST(RiceCalib, RicelengthMeasuresTheContourThroughTheCalibration) {
  // A first-degree PRM with X = u / 12 mm and Y = v / 6 mm: a bar 72 px long
  // is 6 mm lying along x and 12 mm standing along y.
  const std::string file = temp_path("aniso.yaml");
  auto model = std::make_shared<rice::PrmModel>(1, cv::Point2d(0, 0), 1.0, std::vector<double>{0, 1.0 / 12, 0},
                                                std::vector<double>{0, 0, 1.0 / 6});
  rice::write_calibration_file(file, rice::Calibration(model, cv::Size(300, 300)));
  const std::string chain = "ricecalib calibration-file=" + file +
                            " ! ricesegment clump-area-mm2=40 ! ricesingles limits=fixed max-length-mm=20 max-width-mm=10 ! ricelength "
                            "boundary=pixel-squares definition=bounding-box";
  cv::Mat lying(300, 300, CV_8UC1, cv::Scalar(15)), standing(300, 300, CV_8UC1, cv::Scalar(15));
  cv::rectangle(lying, cv::Rect(100, 140, 72, 24), cv::Scalar(200), cv::FILLED);
  cv::rectangle(standing, cv::Rect(140, 100, 24, 72), cv::Scalar(200), cv::FILLED);
  GstBuffer* a = run_chain(chain, lying);
  GstBuffer* b = run_chain(chain, standing);
  ASSERT_EQ(frame_of(a)->n_objects, 1u);
  ASSERT_EQ(frame_of(b)->n_objects, 1u);
  EXPECT_NEAR(frame_of(a)->objects[0].length_mm, 6.0, 1e-6);
  EXPECT_NEAR(frame_of(b)->objects[0].length_mm, 12.0, 1e-6);
  // eq. 4.13: every pixel is 1/12 x 1/6 mm^2.
  EXPECT_NEAR(frame_of(a)->objects[0].area_mm2, 72 * 24 / 72.0, 1e-6);
  EXPECT_EQ(frame_of(a)->calibration_method, (guint32)RICE_CALIBRATION_PRM);
  gst_buffer_unref(a);
  gst_buffer_unref(b);
  g_remove(file.c_str());
}

TEST(RiceCalib, AVideoscaleAfterRicecalibKeepsTheLengthsInCalibratedMillimetres) {
  // The anisotropic calibration above, and the frame halved by videoscale
  // before measuring: the bar is 36 x 12 pixels now, still 6 mm long.
  const std::string file = temp_path("scaled.yaml");
  auto model = std::make_shared<rice::PrmModel>(1, cv::Point2d(0, 0), 1.0, std::vector<double>{0, 1.0 / 12, 0},
                                                std::vector<double>{0, 0, 1.0 / 6});
  rice::write_calibration_file(file, rice::Calibration(model, cv::Size(300, 300)));
  cv::Mat lying(300, 300, CV_8UC1, cv::Scalar(15));
  cv::rectangle(lying, cv::Rect(100, 140, 72, 24), cv::Scalar(200), cv::FILLED);
  GstBuffer* out = run_chain("ricecalib calibration-file=" + file +
                                 " ! videoscale ! video/x-raw,width=150,height=150 ! ricesegment clump-area-mm2=40 ! ricesingles limits=fixed "
                                 "max-length-mm=20 max-width-mm=10 ! ricelength boundary=pixel-squares "
                                 "definition=bounding-box",
                             lying);
  ASSERT_EQ(frame_of(out)->n_objects, 1u);
  EXPECT_EQ(frame_of(out)->calibration_method, (guint32)RICE_CALIBRATION_PRM);
  // Resampling blurs the ends by up to a pixel of the new frame (1/6 mm along x).
  EXPECT_NEAR(frame_of(out)->objects[0].length_mm, 6.0, 0.17);
  gst_buffer_unref(out);
  g_remove(file.c_str());
}
