// ricesingles: LWC statuses on drawn kernels, and the upstream requirement.
#include <gtest/gtest.h>

#include <cstring>

#include <opencv2/imgproc.hpp>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
const RiceObject* object_near(const RiceFrame* f, double x, double y, double tol) {
  for (guint i = 0; i < f->n_objects; ++i)
    if (std::hypot(f->objects[i].centroid_x - x, f->objects[i].centroid_y - y) < tol) return &f->objects[i];
  return nullptr;
}

}  // namespace

TEST(RiceSingles, SeparateKernelsAreSingleAndTouchingPairsAreNot) {
  // 6.6 x 2 mm kernels at 12 px/mm: 79 x 24 px.
  const cv::Mat img = draw_ellipses(800, 600,
                                    {
                                        {{100, 100}, {79, 24}, 20},   // alone
                                        {{300, 100}, {79, 24}, 0},    // side by side with the next:
                                        {{300, 122}, {79, 24}, 0},    //   too wide
                                        {{150, 300}, {79, 24}, 0},    // end to end with the next:
                                        {{226, 300}, {79, 24}, 0},    //   too long
                                        {{500, 400}, {79, 24}, 30},   // crossing the next in an X:
                                        {{500, 400}, {79, 24}, 150},  //   corners
                                    });
  // Two whole 79 x 24 px kernels make about 2 x 1490 px, above the thesis's
  // clump area of 2,500 px: raise it so that the pairs reach the LWC test.
  GstBuffer* out = run_chain("ricesegment clump-area-mm2=27.8 ! ricesingles", img);
  const RiceFrame* f = frame_of(out);
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(f->stages & RICE_STAGE_SINGLES);
  ASSERT_EQ(f->n_objects, 4u);
  EXPECT_EQ(object_near(f, 100, 100, 2)->status, RICE_OBJECT_STATUS_SINGLE);
  EXPECT_EQ(object_near(f, 300, 111, 3)->status, RICE_OBJECT_STATUS_TOUCHING);
  EXPECT_EQ(object_near(f, 188, 300, 3)->status, RICE_OBJECT_STATUS_TOUCHING);
  EXPECT_EQ(object_near(f, 500, 400, 3)->status, RICE_OBJECT_STATUS_TOUCHING);
  gst_buffer_unref(out);
}

TEST(RiceSingles, EdgeObjectsKeepTheirStatus) {
  const cv::Mat img = draw_ellipses(400, 300, {{{10, 150}, {79, 24}, 0}, {{200, 150}, {79, 24}, 0}});
  GstBuffer* out = run_chain("ricesegment ! ricesingles", img);
  const RiceFrame* f = frame_of(out);
  EXPECT_EQ(count_status(f, RICE_OBJECT_STATUS_EDGE), 1u);
  EXPECT_EQ(count_status(f, RICE_OBJECT_STATUS_SINGLE), 1u);
  gst_buffer_unref(out);
}

TEST(RiceSingles, MaxWidthPropertyIsUsed) {
  // With max-width-mm 1.5, a 2 mm wide kernel counts as touching.
  const cv::Mat img = draw_ellipses(400, 300, {{{200, 150}, {79, 24}, 0}});
  GstBuffer* out = run_chain("ricesegment ! ricesingles limits=fixed max-width-mm=1.5", img);
  EXPECT_EQ(count_status(frame_of(out), RICE_OBJECT_STATUS_TOUCHING), 1u);
  gst_buffer_unref(out);
}

TEST(RiceSingles, CornerWindowFollowsTheCalibratedScaleByDefault) {
  // A 6.6 x 2 mm kernel at 20 px/mm with a nick 2 px wide and 2 deep (0.1 mm)
  // in its side (the library's AtTwentyPxPerMmATwoPixelNickIsNoJunction...):
  // the default window takes ricecalib's scale (11 x 11 here) and keeps the
  // kernel single; the thesis's 7 x 7 reads the nick as a junction.
  cv::Mat img(400, 400, CV_8UC1, cv::Scalar(15));
  cv::ellipse(img, cv::Point(200, 200), cv::Size(66, 20), 0, 0, 360, cv::Scalar(200), cv::FILLED);
  cv::rectangle(img, cv::Rect(199, 180, 2, 2), cv::Scalar(15), cv::FILLED);
  const std::string head = "ricecalib pixels-per-mm=20 ! ricesegment ! ricesingles limits=fixed";
  GstBuffer* by_default = run_chain(head, img);
  GstBuffer* seven = run_chain(head + " corner-window=7", img);
  ASSERT_EQ(frame_of(by_default)->n_objects, 1u);
  ASSERT_EQ(frame_of(seven)->n_objects, 1u);
  EXPECT_EQ(frame_of(by_default)->objects[0].status, RICE_OBJECT_STATUS_SINGLE);
  EXPECT_EQ(frame_of(seven)->objects[0].status, RICE_OBJECT_STATUS_TOUCHING);
  gst_buffer_unref(by_default);
  gst_buffer_unref(seven);
}

TEST(RiceSingles, CornerWindowDefaultsToByTheScaleAndRefusesSizesWithoutACentre) {
  GstElement* e = gst_element_factory_make("ricesingles", nullptr);
  ASSERT_NE(e, nullptr);
  gint w = -1;
  g_object_get(e, "corner-window", &w, nullptr);
  EXPECT_EQ(w, 0);
  g_object_set(e, "corner-window", 11, nullptr);
  for (gint refused : {1, 8}) {
    g_object_set(e, "corner-window", refused, nullptr);
    g_object_get(e, "corner-window", &w, nullptr);
    EXPECT_EQ(w, 11) << refused;
  }
  g_object_set(e, "corner-window", 0, nullptr);
  g_object_get(e, "corner-window", &w, nullptr);
  EXPECT_EQ(w, 0);
  gst_object_unref(e);
}

TEST(RiceSingles, NeedsRicesegmentUpstream) {
  RunResult r = run_pipeline("videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesingles ! fakesink");
  EXPECT_NE(r.error.find("ricesegment"), std::string::npos) << r.error;
}

#include <glib/gstdio.h>

#include <filesystem>

namespace {
struct ThumbDir {
  std::string path;
  ThumbDir() {
    gchar* p = g_dir_make_tmp("rice-thumbs-XXXXXX", nullptr);
    path = p;
    g_free(p);
  }
  ~ThumbDir() { std::filesystem::remove_all(path); }
};
}  // namespace

TEST(RiceSinglesThumbnails, OnePngPerObjectInItsStatusFolder) {
  ThumbDir dir;
  const cv::Mat img = draw_ellipses(400, 300,
                                    {{{100, 100}, {79, 24}, 20},                            // single
                                     {{250, 200}, {79, 24}, 0}, {{250, 222}, {79, 24}, 0},  // touching pair
                                     {{10, 150}, {79, 24}, 0}});                            // cut by the edge
  GstBuffer* out = run_chain("ricesegment clump-area-mm2=27.8 ! ricesingles thumbnails-location=" + dir.path, img);
  const RiceFrame* f = frame_of(out);
  ASSERT_EQ(f->n_objects, 3u);
  namespace fs = std::filesystem;
  int files = 0;
  for (guint i = 0; i < f->n_objects; ++i) {
    const RiceObject& o = f->objects[i];
    const char* label = o.status == RICE_OBJECT_STATUS_SINGLE     ? "single"
                        : o.status == RICE_OBJECT_STATUS_TOUCHING ? "touching"
                                                                  : "edge";
    char name[64];
    std::snprintf(name, sizeof name, "f%06llu_o%04u.png", (unsigned long long)f->frame_index, o.id);
    EXPECT_TRUE(fs::exists(fs::path(dir.path) / label / name)) << label << "/" << name;
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir.path)) files += entry.is_regular_file();
  EXPECT_EQ(files, 3);
  EXPECT_TRUE(fs::is_directory(fs::path(dir.path) / "single"));
  EXPECT_TRUE(fs::is_directory(fs::path(dir.path) / "touching"));
  EXPECT_TRUE(fs::is_directory(fs::path(dir.path) / "edge"));
  gst_buffer_unref(out);
}

// GRAY16_LE frames (a Mono12 camera): the same statuses and the same
// thumbnails as from the GRAY8 frame. A thumbnail is the object's binary mask
// (from its contour, not its pixels), so it is an 8-bit PNG whatever the depth.
TEST(RiceSinglesThumbnails, Gray16FramesGiveTheSameStatusesAndThumbnails) {
  ThumbDir dir8, dir16;
  const cv::Mat img8 = draw_ellipses(401, 300,
                                     {{{100, 100}, {79, 24}, 20},
                                      {{250, 200}, {79, 24}, 0}, {{250, 222}, {79, 24}, 0},
                                      {{10, 150}, {79, 24}, 0}});
  cv::Mat img16;
  img8.convertTo(img16, CV_16U, 4095.0 / 255.0);
  GstBuffer* out8 = run_chain("ricesegment clump-area-mm2=27.8 ! ricesingles thumbnails-location=" + dir8.path, img8);
  GstBuffer* out16 = run_chain("ricesegment clump-area-mm2=27.8 ! ricesingles thumbnails-location=" + dir16.path, img16);
  const RiceFrame* f8 = frame_of(out8);
  const RiceFrame* f16 = frame_of(out16);
  ASSERT_NE(f16, nullptr);
  ASSERT_EQ(f16->n_objects, 3u);
  ASSERT_EQ(f8->n_objects, f16->n_objects);
  EXPECT_EQ(count_status(f16, RICE_OBJECT_STATUS_SINGLE), 1u);
  EXPECT_EQ(count_status(f16, RICE_OBJECT_STATUS_TOUCHING), 1u);
  EXPECT_EQ(count_status(f16, RICE_OBJECT_STATUS_EDGE), 1u);
  namespace fs = std::filesystem;
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir8.path)) {
    if (!entry.is_regular_file()) continue;
    const fs::path twin = fs::path(dir16.path) / fs::relative(entry.path(), dir8.path);
    ASSERT_TRUE(fs::exists(twin)) << twin;
    gchar *a = nullptr, *b = nullptr;
    gsize na = 0, nb = 0;
    ASSERT_TRUE(g_file_get_contents(entry.path().c_str(), &a, &na, nullptr));
    ASSERT_TRUE(g_file_get_contents(twin.c_str(), &b, &nb, nullptr));
    EXPECT_TRUE(na == nb && std::memcmp(a, b, na) == 0) << twin;
    g_free(a);
    g_free(b);
    ++compared;
  }
  EXPECT_EQ(compared, 3);
  gst_buffer_unref(out8);
  gst_buffer_unref(out16);
}

TEST(RiceSinglesThumbnails, UnwritableFolderIsAnErrorAtStartNamingThePath) {
  ThumbDir dir;
  const std::string file = dir.path + "/plain-file";
  g_file_set_contents(file.c_str(), "x", 1, nullptr);
  const std::string location = file + "/thumbs";
  RunResult r = run_pipeline(
      "videotestsrc num-buffers=1 ! video/x-raw,format=GRAY8,width=64,height=48 ! ricesegment ! "
      "ricesingles thumbnails-location=" + location + " ! fakesink");
  EXPECT_NE(r.error.find(location), std::string::npos) << r.error;
}
