// ricesimsrc: caps from properties, determinism, truth meta, bad settings.
#include <gtest/gtest.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
std::vector<std::vector<guint8>> pull_frames(const std::string& desc, int n, std::vector<guint>* singles = nullptr) {
  GstHarness* h = gst_harness_new_parse(desc.c_str());
  gst_harness_play(h);
  std::vector<std::vector<guint8>> frames;
  for (int i = 0; i < n; ++i) {
    GstBuffer* b = gst_harness_pull(h);
    if (!b) break;
    GstMapInfo map;
    gst_buffer_map(b, &map, GST_MAP_READ);
    frames.emplace_back(map.data, map.data + map.size);
    gst_buffer_unmap(b, &map);
    GstCustomMeta* m = gst_buffer_get_custom_meta(b, "RiceSimTruthMeta");
    EXPECT_NE(m, nullptr);
    if (m && singles) {
      guint s = 0;
      gst_structure_get_uint(gst_custom_meta_get_structure(m), "singles", &s);
      singles->push_back(s);
      const GValue* kernels = gst_structure_get_value(gst_custom_meta_get_structure(m), "kernels");
      EXPECT_NE(kernels, nullptr);
      EXPECT_GE(gst_value_list_get_size(kernels), s);
    }
    gst_buffer_unref(b);
  }
  gst_harness_teardown(h);
  return frames;
}
}  // namespace

TEST(RiceSimSrc, CapsFollowTheProperties) {
  GstHarness* h = gst_harness_new_parse("ricesimsrc width=320 height=240 framerate=10/1 num-buffers=1");
  gst_harness_play(h);
  GstBuffer* b = gst_harness_pull(h);
  ASSERT_NE(b, nullptr);
  GstCaps* caps = gst_pad_get_current_caps(h->sinkpad);
  GstVideoInfo info;
  ASSERT_TRUE(gst_video_info_from_caps(&info, caps));
  EXPECT_EQ(GST_VIDEO_INFO_FORMAT(&info), GST_VIDEO_FORMAT_GRAY8);
  EXPECT_EQ(GST_VIDEO_INFO_WIDTH(&info), 320);
  EXPECT_EQ(GST_VIDEO_INFO_HEIGHT(&info), 240);
  EXPECT_EQ(GST_VIDEO_INFO_FPS_N(&info), 10);
  EXPECT_EQ(GST_BUFFER_PTS(b), 0u);
  EXPECT_EQ(GST_BUFFER_DURATION(b), GST_SECOND / 10);
  gst_caps_unref(caps);
  gst_buffer_unref(b);
  gst_harness_teardown(h);
}

TEST(RiceSimSrc, SameSeedSameFramesOtherSeedOtherFrames) {
  std::vector<guint> singles;
  const auto a = pull_frames("ricesimsrc seed=11 width=640 height=480 num-buffers=3", 3, &singles);
  const auto b = pull_frames("ricesimsrc seed=11 width=640 height=480 num-buffers=3", 3);
  const auto c = pull_frames("ricesimsrc seed=12 width=640 height=480 num-buffers=3", 3);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  unsigned total = 0;
  for (guint s : singles) total += s;
  EXPECT_GT(total, 0u);
}

TEST(RiceSimSrc, StopsAfterNumBuffers) {
  RunResult r = run_pipeline("ricesimsrc num-buffers=5 width=64 height=48 ! fakesink");
  EXPECT_EQ(r.error, "");
}

TEST(RiceSimSrc, OutOfRangePropertyIsRefused) {
  GstElement* e = gst_element_factory_make("ricesimsrc", nullptr);
  double cov = 0;
  g_object_get(e, "coverage", &cov, nullptr);
  const double before = cov;
  GValue v = G_VALUE_INIT;
  g_value_init(&v, G_TYPE_DOUBLE);
  g_value_set_double(&v, 7.0);
  // GLib refuses out-of-range values with a warning and keeps the old one.
  g_object_set_property(G_OBJECT(e), "coverage", &v);
  g_object_get(e, "coverage", &cov, nullptr);
  EXPECT_EQ(cov, before);
  gst_object_unref(e);
}

TEST(RiceSimSrc, LensChangesTheFramesAndTheDefaultIsNoLens) {
  const auto flat = pull_frames("ricesimsrc seed=11 width=640 height=480 num-buffers=2", 2);
  const auto none = pull_frames("ricesimsrc seed=11 width=640 height=480 num-buffers=2 lens=none", 2);
  const auto barrel = pull_frames("ricesimsrc seed=11 width=640 height=480 num-buffers=2 lens=8mm", 2);
  const auto tilted = pull_frames(
      "ricesimsrc seed=11 width=640 height=480 num-buffers=2 lens=8mm lens-overrides=\"lens, tilt-x-deg=(double)5.0\"",
      2);
  ASSERT_EQ(flat.size(), 2u);
  EXPECT_EQ(flat, none);
  EXPECT_NE(flat, barrel);
  EXPECT_NE(barrel, tilted);
}

TEST(RiceSimSrc, TargetSceneIsTheDotGridWithoutTruth) {
  GstHarness* h = gst_harness_new_parse("ricesimsrc scene=target width=400 height=300 num-buffers=2");
  gst_harness_play(h);
  GstBuffer* b = gst_harness_pull(h);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(gst_buffer_get_custom_meta(b, "RiceSimTruthMeta"), nullptr);
  // White Mylar with dark dots: 1 mm dots at 2 mm pitch cover pi/16 of the view (about 20 %).
  GstMapInfo map;
  gst_buffer_map(b, &map, GST_MAP_READ);
  size_t dark = 0;
  for (gsize i = 0; i < map.size; ++i) dark += map.data[i] < 120;
  gst_buffer_unmap(b, &map);
  EXPECT_NEAR(static_cast<double>(dark) / map.size, 3.14159 / 16, 0.05);
  gst_buffer_unref(b);
  gst_harness_teardown(h);
}

TEST(RiceSimSrc, UnknownLensOrOverrideIsAnErrorNamingIt) {
  RunResult preset = run_pipeline("ricesimsrc num-buffers=1 lens=fisheye ! fakesink");
  EXPECT_NE(preset.error.find("fisheye"), std::string::npos) << preset.error;
  RunResult field = run_pipeline("ricesimsrc num-buffers=1 lens=8mm lens-overrides=\"lens, k9=(double)1\" ! fakesink");
  EXPECT_NE(field.error.find("k9"), std::string::npos) << field.error;
}

// kernels=DIR draws real kernels in one layer by default (touching, never
// drawn over each other); kernels-overlap=true places them as the boolean
// model, another scene from the same seed (docs/real-kernels.md).
TEST(RiceSimSrc, KernelsOverlapSelectsTheBooleanScene) {
  const std::string base = std::string("ricesimsrc kernels=") + RICE_TEST_DATA_DIR +
                           "/koklu seed=5 width=480 height=360 coverage=0.15 num-buffers=2";
  const auto one_layer = pull_frames(base, 2);
  const auto explicit_layer = pull_frames(base + " kernels-overlap=false", 2);
  const auto overlapping = pull_frames(base + " kernels-overlap=true", 2);
  ASSERT_EQ(one_layer.size(), 2u);
  ASSERT_EQ(overlapping.size(), 2u);
  EXPECT_EQ(one_layer, explicit_layer);
  EXPECT_NE(one_layer, overlapping);
  GstElement* src = gst_element_factory_make("ricesimsrc", nullptr);
  ASSERT_NE(src, nullptr);
  gboolean overlap = TRUE;
  g_object_get(src, "kernels-overlap", &overlap, nullptr);
  EXPECT_FALSE(overlap);
  gst_object_unref(src);
}
