// ricesimsrc tumbling property (thesis §4.3): tilts reported in the truth.
#include <gtest/gtest.h>

#include <cmath>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
// Tilts (degrees) of the truth kernels of the first buffer of ricesimsrc with these properties.
std::vector<double> tilts_of(const std::string& properties) {
  GstHarness* h = gst_harness_new_parse(("ricesimsrc " + properties).c_str());
  gst_harness_play(h);
  GstBuffer* buffer = gst_harness_pull(h);
  std::vector<double> tilts;
  GstCustomMeta* meta = gst_buffer_get_custom_meta(buffer, "RiceSimTruthMeta");
  EXPECT_NE(meta, nullptr);
  const GstStructure* truth = meta ? gst_custom_meta_get_structure(meta) : nullptr;
  const GValue* kernels = truth ? gst_structure_get_value(truth, "kernels") : nullptr;
  for (guint i = 0; kernels && i < gst_value_list_get_size(kernels); ++i) {
    const GstStructure* k = gst_value_get_structure(gst_value_list_get_value(kernels, i));
    double tilt = NAN;
    EXPECT_TRUE(gst_structure_get_double(k, "tilt-deg", &tilt));
    tilts.push_back(tilt);
  }
  gst_buffer_unref(buffer);
  gst_harness_teardown(h);
  return tilts;
}
}  // namespace

TEST(RiceSimSrcTumbling, DefaultIsFlatAndTumblingOneTiltsEveryKernel) {
  GstElement* e = gst_element_factory_make("ricesimsrc", nullptr);
  double tumbling = -1;
  g_object_get(e, "tumbling", &tumbling, nullptr);
  EXPECT_EQ(tumbling, 0.0);
  gst_object_unref(e);

  const std::vector<double> flat = tilts_of("seed=3");
  ASSERT_GT(flat.size(), 10u);
  for (double t : flat) EXPECT_EQ(t, 0.0);
  const std::vector<double> tilted = tilts_of("seed=3 tumbling=1");
  ASSERT_GT(tilted.size(), 10u);
  for (double t : tilted) {
    EXPECT_GT(t, 0.0);
    EXPECT_LE(t, 90.0);
  }
}
