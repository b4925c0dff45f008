// riceclassify: the length rule on drawn kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <glib/gstdio.h>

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
  // One region-of-interest meta of type rice-grain per measured kernel, written once, with its figures.
  guint rois = 0;
  gpointer state = nullptr;
  while (gst_buffer_iterate_meta_filtered(out, &state, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) ++rois;
  EXPECT_EQ(rois, 2u);
  GstVideoRegionOfInterestMeta* roi = gst_buffer_get_video_region_of_interest_meta_id(out, (gint)object_at_x(f, 300)->id);
  ASSERT_NE(roi, nullptr);
  EXPECT_EQ(roi->roi_type, g_quark_from_string("rice-grain"));
  const GstStructure* s = gst_video_region_of_interest_meta_get_param(roi, "rice-grain");
  ASSERT_NE(s, nullptr);
  EXPECT_STREQ(gst_structure_get_string(s, "class"), "broken");
  EXPECT_STREQ(gst_structure_get_string(s, "status"), "single");
  double length = 0;
  ASSERT_TRUE(gst_structure_get_double(s, "length-mm", &length));
  EXPECT_DOUBLE_EQ(length, object_at_x(f, 300)->length_mm);
  EXPECT_NE(gst_video_region_of_interest_meta_get_param(roi, "detection"), nullptr);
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

// ---------------------------------------------------------------------------
// method=shape and method=cascade (thesis chapter 5) with a model that
// rice-train writes from thumbnails drawn here: whole kernels are ellipses,
// broken ones ellipses cut straight across (sharp corners).
#include <glib/gstdio.h>

#include <cstdlib>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

// Filled kernel mask: an ellipse of full length len_px, width 24 px, cut to
// keep_px of its length (keep_px >= len_px: whole), rotated by angle_deg.
void draw_kernel(cv::Mat& img, cv::Point2d centre, double len_px, double keep_px, double angle_deg, int value) {
  cv::Mat k = cv::Mat::zeros(140, 140, CV_8UC1);
  cv::ellipse(k, cv::RotatedRect({70, 70}, {static_cast<float>(len_px), 24.f}, 0.f), 255, cv::FILLED);
  if (keep_px < len_px) k.colRange(static_cast<int>(70 - len_px / 2 + keep_px), 140).setTo(0);
  const cv::Mat rot = cv::getRotationMatrix2D({70, 70}, angle_deg, 1.0);
  cv::warpAffine(k, k, rot, k.size(), cv::INTER_NEAREST);
  // Centre the kept part on centre.
  const cv::Moments m = cv::moments(k, true);
  const cv::Point shift(static_cast<int>(std::lround(centre.x - m.m10 / m.m00)),
                        static_cast<int>(std::lround(centre.y - m.m01 / m.m00)));
  for (int y = 0; y < k.rows; ++y)
    for (int x = 0; x < k.cols; ++x)
      if (k.at<uint8_t>(y, x)) {
        const int ix = x + shift.x, iy = y + shift.y;
        if (ix >= 0 && iy >= 0 && ix < img.cols && iy < img.rows) img.at<uint8_t>(iy, ix) = static_cast<uint8_t>(value);
      }
}

struct TempDir {
  std::string path;
  TempDir() {
    gchar* p = g_dir_make_tmp("rice-classify-XXXXXX", nullptr);
    path = p;
    g_free(p);
  }
  ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
};

std::string rice_train() { return std::string(g_getenv("RICE_EXPECTED_PLUGIN_DIR")) + "/../tools/rice-train"; }

// 30 whole and 30 broken thumbnails of lengths around tau and above, then
// rice-train on them; returns the model path.
std::string train_model(const TempDir& dir) {
  for (const char* label : {"broken", "head"}) g_mkdir_with_parents((dir.path + "/thumbs/" + label).c_str(), 0755);
  for (int i = 0; i < 60; ++i) {
    const bool broken = i % 2 == 0;
    cv::Mat mask = cv::Mat::zeros(120, 120, CV_8UC1);
    const double len = broken ? 90 + (i % 5) * 4 : 56 + (i % 7) * 4;  // whole: 4.7-6.7 mm
    const double keep = broken ? 52 + (i % 6) * 3 : len;              // broken: 4.3-5.6 mm
    draw_kernel(mask, {60, 60}, len, keep, 13.0 * i, 255);
    char name[64];
    std::snprintf(name, sizeof name, "/thumbs/%s/f%06d_o%04d.png", broken ? "broken" : "head", i, 0);
    cv::imwrite(dir.path + name, mask);
  }
  const std::string model = dir.path + "/model.yml";
  const std::string cmd = rice_train() + " --thumbnails " + dir.path + "/thumbs --pixels-per-mm 12 --output " + model +
                          " 2> " + dir.path + "/train.log";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return model;
}

// A 5.2 mm piece cut from a long kernel (length rule: head, shape: broken) at
// x = 100, a whole 5.2 mm kernel (head either way) at x = 300, and a whole
// 6.6 mm kernel at x = 500.
cv::Mat marginal_frame() {
  cv::Mat img(200, 600, CV_8UC1, cv::Scalar(15));
  draw_kernel(img, {100, 100}, 100, 62.4, 20, 200);
  draw_kernel(img, {300, 100}, 62.4, 62.4, -35, 200);
  draw_kernel(img, {500, 100}, 79.2, 79.2, 75, 200);
  return img;
}

}  // namespace

TEST(RiceClassifyShape, ShapeCatchesTheCutKernelThatLengthCallsHead) {
  TempDir dir;
  const std::string model = train_model(dir);
  const cv::Mat img = marginal_frame();
  GstBuffer* by_length = run_chain("ricesegment ! ricesingles ! ricelength ! riceclassify", img);
  ASSERT_NE(object_at_x(frame_of(by_length), 100), nullptr);
  EXPECT_GT(object_at_x(frame_of(by_length), 100)->length_mm, 4.95);
  EXPECT_EQ(object_at_x(frame_of(by_length), 100)->grain_class, RICE_GRAIN_CLASS_HEAD);
  gst_buffer_unref(by_length);

  GstBuffer* out = run_chain("ricesegment ! ricesingles ! ricelength ! riceclassify method=shape model-file=" + model, img);
  const RiceFrame* f = frame_of(out);
  const RiceObject* cut = object_at_x(f, 100);
  const RiceObject* whole = object_at_x(f, 300);
  ASSERT_NE(cut, nullptr);
  ASSERT_NE(whole, nullptr);
  EXPECT_EQ(cut->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_GT(cut->p_broken, 0.5);
  EXPECT_LT(cut->p_broken, 1.0);  // a posterior, never certain (Omega)
  EXPECT_EQ(whole->grain_class, RICE_GRAIN_CLASS_HEAD);
  EXPECT_LT(whole->p_broken, 0.5);
  EXPECT_GT(whole->p_broken, 0.0);
  gst_buffer_unref(out);
}

TEST(RiceClassifyShape, CascadeUsesLengthOutsideTheMargin) {
  TempDir dir;
  const std::string model = train_model(dir);
  GstBuffer* out = run_chain(
      "ricesegment ! ricesingles ! ricelength ! riceclassify method=cascade margin-mm=0.5 estimator=rank-votingsplit "
      "model-file=" + model,
      marginal_frame());
  const RiceFrame* f = frame_of(out);
  // 5.2 mm is within 0.5 mm of tau = 4.95: shape decides; 6.6 mm is not: length, p_broken exactly 0.
  EXPECT_EQ(object_at_x(f, 100)->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_GT(object_at_x(f, 100)->p_broken, 0.5);
  EXPECT_EQ(object_at_x(f, 500)->grain_class, RICE_GRAIN_CLASS_HEAD);
  EXPECT_EQ(object_at_x(f, 500)->p_broken, 0.0);
  gst_buffer_unref(out);
}

// A blend's tau follows its longest variety: head-length-mm=8.6 puts tau at 6.45 mm, 1.25 mm above both 5.2 mm
// kernels. By default (margin-below-mm 2) shape reaches them: the whole one is head, the cut one broken, each with
// a posterior. With margin-below-mm=0 (the thesis's symmetric cascade) the length rule calls both broken, certain.
TEST(RiceClassifyShape, CascadeReachesShortWholeKernelsFarBelowTau) {
  TempDir dir;
  const std::string model = train_model(dir);
  const std::string chain =
      "ricesegment ! ricesingles ! ricelength ! riceclassify method=cascade head-length-mm=8.6 "
      "model-file=" +
      model;
  GstBuffer* wide = run_chain(chain, marginal_frame());
  const RiceFrame* f = frame_of(wide);
  EXPECT_NEAR(f->threshold_mm, 6.45, 1e-9);
  ASSERT_NE(object_at_x(f, 300), nullptr);
  EXPECT_NEAR(object_at_x(f, 300)->length_mm, 5.2, 0.2);
  EXPECT_EQ(object_at_x(f, 300)->grain_class, RICE_GRAIN_CLASS_HEAD);
  EXPECT_GT(object_at_x(f, 300)->p_broken, 0.0);
  EXPECT_EQ(object_at_x(f, 100)->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_LT(object_at_x(f, 100)->p_broken, 1.0);
  gst_buffer_unref(wide);
  GstBuffer* symmetric = run_chain(chain + " margin-below-mm=0", marginal_frame());
  f = frame_of(symmetric);
  EXPECT_EQ(object_at_x(f, 300)->grain_class, RICE_GRAIN_CLASS_BROKEN);
  EXPECT_EQ(object_at_x(f, 300)->p_broken, 1.0);
  EXPECT_EQ(object_at_x(f, 100)->p_broken, 1.0);
  gst_buffer_unref(symmetric);
}

namespace {
std::string start_error(const std::string& classify) {
  return run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesegment ! "
                      "ricesingles ! ricelength ! " + classify + " ! fakesink")
      .error;
}
}  // namespace

TEST(RiceClassifyShape, ModelProblemsAreErrorsAtStartNamingTheFile) {
  EXPECT_NE(start_error("riceclassify method=shape").find("model-file"), std::string::npos);
  const std::string missing = start_error("riceclassify method=cascade model-file=/nonexistent/shape.yml");
  EXPECT_NE(missing.find("/nonexistent/shape.yml"), std::string::npos) << missing;
  TempDir dir;
  const std::string bad = dir.path + "/v9.yml";
  std::ofstream(bad) << "%YAML:1.0\n---\nformat: \"rice-shape-model\"\nversion: 9\n";
  const std::string wrong = start_error("riceclassify method=shape model-file=" + bad);
  EXPECT_NE(wrong.find("version 9"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find(bad), std::string::npos) << wrong;
  const std::string corrupt = dir.path + "/corrupt.yml";
  std::ofstream(corrupt) << "\x01\x02 not yaml [";
  EXPECT_NE(start_error("riceclassify method=shape model-file=" + corrupt).find(corrupt), std::string::npos);
  // The length rule needs no model.
  EXPECT_EQ(start_error("riceclassify model-file=/nonexistent/shape.yml"), "");
}

TEST(RiceClassifyShape, PropertiesAreRegisteredEnums) {
  GstElement* e = gst_element_factory_make("riceclassify", nullptr);
  ASSERT_NE(e, nullptr);
  GParamSpec* method = g_object_class_find_property(G_OBJECT_GET_CLASS(e), "method");
  ASSERT_NE(method, nullptr);
  EXPECT_TRUE(G_IS_PARAM_SPEC_ENUM(method));
  gint m = -1;
  g_object_get(e, "method", &m, nullptr);
  EXPECT_EQ(m, 0);  // length by default
  gst_util_set_object_arg(G_OBJECT(e), "estimator", "confmat-rank-votingsplit");
  gchar* k = nullptr;
  guint kk = 99;
  g_object_get(e, "k", &kk, nullptr);
  EXPECT_EQ(kk, 0u);
  g_free(k);
  gdouble below = 0;
  g_object_get(e, "margin-below-mm", &below, nullptr);
  EXPECT_DOUBLE_EQ(below, 2.0);
  gst_object_unref(e);
}

// head-length-auto: a 7.5 mm variety measured with the 6.6 mm default learns
// its whole-kernel length, and tau follows; the estimate is in each batch line.
TEST(RiceClassify, HeadLengthAutoFollowsTheVariety) {
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=40 seed=3 head-length-mm=7.5 broken-fraction=0.2 ! ricesegment clump-area-mm2=27.8 ! "
      "ricesingles limits=fixed max-length-mm=9.5 ! ricelength ! riceclassify head-length-auto=true head-length-mm=6.6 ! "
      "ricebatch batch-grains=400 ! fakesink",
      "rice-batch");
  ASSERT_EQ(r.error, "");
  ASSERT_GE(r.messages.size(), 3u);
  double first = 0, last = 0, tau = 0;
  gst_structure_get_double(r.messages.front(), "head_length_mm", &first);
  gst_structure_get_double(r.messages[r.messages.size() - 2], "head_length_mm", &last);
  gst_structure_get_double(r.messages[r.messages.size() - 2], "threshold_mm", &tau);
  EXPECT_NEAR(last, 7.5, 0.15);
  EXPECT_NEAR(tau, 0.75 * last, 1e-9);
  // The first batch waits for the estimate (200 kernels) and carries it, not the 6.6 mm stand-in.
  EXPECT_NEAR(first, 7.5, 0.2);
  gboolean settled = FALSE;
  EXPECT_TRUE(gst_structure_get_boolean(r.messages.front(), "head_length_settled", &settled));
  EXPECT_TRUE(settled);
}

namespace {
double number_after(const std::string& line, const std::string& key) {
  const size_t at = line.find("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  const std::string rest = line.substr(at + key.size() + 3);
  return rest.rfind("null", 0) == 0 ? NAN : std::stod(rest);
}
}  // namespace

// The field case: a short variety (5.0 mm whole kernels, none broken) under the
// 6.6 mm stand-in (tau 4.95 mm) read half "broken" until the estimate took
// over, and the first batch mixed both thresholds. Now the kernels seen while
// the head length learns are held and counted with the settled tau: the first
// batch's broken count is exactly its singles shorter than its one tau.
TEST(RiceClassify, HeadLengthAutoFirstBatchUsesOneThreshold) {
  gchar* dir = g_dir_make_tmp("riceclassify-XXXXXX", nullptr);
  const std::string grains = std::string(dir) + "/grains.jsonl";
  RunResult r = run_pipeline(
      "ricesimsrc num-buffers=24 seed=4 head-length-mm=5.0 broken-fraction=0 ! ricesegment ! ricesingles ! "
      "ricelength ! riceclassify head-length-auto=true head-length-mm=6.6 ! ricebatch batch-grains=100 "
      "grains-location=" + grains + " ! fakesink",
      "rice-batch");
  ASSERT_EQ(r.error, "");
  ASSERT_GE(r.messages.size(), 2u);
  const GstStructure* first = r.messages.front();
  double tau = 0, pct = -1, head = 0;
  guint64 frames = 0, singles = 0, broken = 0;
  gboolean settled = FALSE;
  gst_structure_get_double(first, "threshold_mm", &tau);
  gst_structure_get_double(first, "head_length_mm", &head);
  gst_structure_get_double(first, "broken_pct_count", &pct);
  gst_structure_get_uint64(first, "frames", &frames);
  gst_structure_get_uint64(first, "singles", &singles);
  gst_structure_get_uint64(first, "broken_count", &broken);
  gst_structure_get_boolean(first, "head_length_settled", &settled);
  EXPECT_TRUE(settled);
  EXPECT_NEAR(head, 5.0, 0.2);
  EXPECT_NEAR(tau, 0.75 * head, 1e-9);
  EXPECT_GE(singles, 200u);  // held until the estimate existed
  EXPECT_LT(pct, 2.0);       // not the 24.7 % of a mixed batch
  // One threshold: the broken count is the singles of its frames shorter than tau (riceclassify's own
  // classes in the object lines are the provisional ones for the early frames).
  std::ifstream in(grains);
  guint64 shorter = 0, measured = 0, provisional_broken = 0;
  for (std::string line; std::getline(in, line);) {
    if (number_after(line, "frame") >= static_cast<double>(frames)) continue;
    const double length = number_after(line, "length_mm");
    if (line.find("\"status\":\"single\"") == std::string::npos || !std::isfinite(length)) continue;
    ++measured;
    shorter += length < tau;
    provisional_broken += line.find("\"class\":\"broken\"") != std::string::npos;
  }
  EXPECT_EQ(measured, singles);
  EXPECT_EQ(broken, shorter);
  EXPECT_GT(provisional_broken, 10 * (broken + 1));  // what the stand-in tau said of the same kernels
  g_remove(grains.c_str());
  g_rmdir(dir);
  g_free(dir);
}
