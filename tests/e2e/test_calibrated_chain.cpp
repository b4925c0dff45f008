// End to end through a distorted lens (issue #4 acceptance): ricecalib fits a
// PRM from the simulated target seen through the 8 mm preset, then kernels of
// known length all over the distorted field measure with a mean error that
// does not depend on where they are. Without the calibration they do.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glib/gstdio.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {

const char* truth_meta_name = "RiceSimTruthMeta";

struct ZoneErrors {
  std::vector<double> centre, outer;  // measured - true length, mm
  void add(double r, double error) {
    if (r < 1.0 / 3.0) centre.push_back(error);
    if (r >= 2.0 / 3.0) outer.push_back(error);
  }
};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}

// Each measured single matched to the simulator's single kernel whose image centroid is nearest (within 4 px).
void collect(GstBuffer* buffer, ZoneErrors* zones) {
  RiceFrameMeta* fm = gst_buffer_get_rice_frame_meta(buffer);
  GstCustomMeta* tm = gst_buffer_get_custom_meta(buffer, truth_meta_name);
  if (!fm || !tm) return;
  const RiceFrame* f = fm->frame;
  const GValue* kernels = gst_structure_get_value(gst_custom_meta_get_structure(tm), "kernels");
  const double cx = (f->width - 1) / 2.0, cy = (f->height - 1) / 2.0, half_diagonal = std::hypot(cx, cy);
  for (guint i = 0; i < f->n_objects; ++i) {
    const RiceObject& o = f->objects[i];
    if (o.status != RICE_OBJECT_STATUS_SINGLE || std::isnan(o.length_mm)) continue;
    double best = 4.0, true_length = NAN;
    for (guint k = 0; k < gst_value_list_get_size(kernels); ++k) {
      const GstStructure* ks = gst_value_get_structure(gst_value_list_get_value(kernels, k));
      double x = 0, y = 0, length = 0;
      gst_structure_get_double(ks, "x", &x);
      gst_structure_get_double(ks, "y", &y);
      gst_structure_get_double(ks, "length-mm", &length);
      const double d = std::hypot(x - o.centroid_x, y - o.centroid_y);
      if (d < best && g_strcmp0(gst_structure_get_string(ks, "status"), "single") == 0) {
        best = d;
        true_length = length;
      }
    }
    if (!std::isnan(true_length))
      zones->add(std::hypot(o.centroid_x - cx, o.centroid_y - cy) / half_diagonal, o.length_mm - true_length);
  }
}

void on_handoff(GstElement*, GstBuffer* buffer, GstPad*, gpointer zones) { collect(buffer, (ZoneErrors*)zones); }

ZoneErrors measure(const std::string& source_and_chain) {
  ZoneErrors zones;
  GError* err = nullptr;
  GstElement* pipeline =
      gst_parse_launch((source_and_chain + " ! fakesink name=sink signal-handoffs=true").c_str(), &err);
  EXPECT_EQ(err, nullptr) << (err ? err->message : "");
  if (!pipeline) return zones;
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  g_signal_connect(sink, "handoff", G_CALLBACK(on_handoff), &zones);
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  GstBus* bus = gst_element_get_bus(pipeline);
  GstMessage* m = gst_bus_timed_pop_filtered(bus, 300 * GST_SECOND,
                                             (GstMessageType)(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  EXPECT_NE(m, nullptr);
  if (m && GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR) {
    GError* e = nullptr;
    gst_message_parse_error(m, &e, nullptr);
    ADD_FAILURE() << e->message;
    g_error_free(e);
  }
  if (m) gst_message_unref(m);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(bus);
  gst_object_unref(sink);
  gst_object_unref(pipeline);
  return zones;
}

}  // namespace

TEST(CalibratedChain, LengthErrorDoesNotDependOnPositionInADistortedField) {
  const std::string file = std::string(g_get_tmp_dir()) + "/calibrated-chain-" + std::to_string(getpid()) + ".yaml";
  // Fit from a target rotated 3 degrees; the rice is another scene at another seed.
  RunResult fit = run_pipeline("ricesimsrc scene=target lens=8mm target-rotation-deg=3 seed=11 num-buffers=2 ! "
                               "ricecalib mode=calibrate method=prm calibration-file=" +
                               file + " ! fakesink");
  ASSERT_EQ(fit.error, "");
  ASSERT_TRUE(g_file_test(file.c_str(), G_FILE_TEST_EXISTS));

  // High coverage fills the field quickly; only whole, single kernels are compared.
  const std::string source = "ricesimsrc lens=8mm coverage=0.08 broken-fraction=0.2 seed=12 num-buffers=40";
  const std::string chain = " ! ricesegment ! ricesingles ! ricelength";
  const ZoneErrors calibrated = measure(source + " ! ricecalib calibration-file=" + file + chain);
  const ZoneErrors uncalibrated = measure(source + " ! ricecalib pixels-per-mm=12" + chain);
  ASSERT_GT(calibrated.centre.size(), 150u);
  ASSERT_GT(calibrated.outer.size(), 150u);
  const double calibrated_shift = mean(calibrated.outer) - mean(calibrated.centre);
  const double uncalibrated_shift = mean(uncalibrated.outer) - mean(uncalibrated.centre);
  RecordProperty("calibrated_outer_minus_centre_mm", std::to_string(calibrated_shift));
  RecordProperty("uncalibrated_outer_minus_centre_mm", std::to_string(uncalibrated_shift));
  // Issue #4: less than 0.02 mm between the outer third of the field and its centre.
  EXPECT_LT(std::abs(calibrated_shift), 0.02) << "centre " << mean(calibrated.centre) << " mm (n "
                                              << calibrated.centre.size() << "), outer " << mean(calibrated.outer)
                                              << " mm (n " << calibrated.outer.size() << ")";
  // And the lens really does distort: the barrel shrinks kernels at the edge by much more.
  EXPECT_LT(uncalibrated_shift, -0.1) << "centre " << mean(uncalibrated.centre) << ", outer "
                                      << mean(uncalibrated.outer);
  g_remove(file.c_str());
}
