#include "gst_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace rice_test {

// Pixel-exact: a pixel is foreground when its centre lies inside the ellipse,
// so the expected pixel area is close to pi a b and the extent along the
// major axis close to the full axis (unlike cv::ellipse, whose filled shape
// includes its one-pixel outline).
cv::Mat draw_ellipses(int width, int height, const std::vector<Ellipse>& ellipses, int background, int foreground) {
  cv::Mat img(height, width, CV_8UC1, cv::Scalar(background));
  for (const Ellipse& e : ellipses) {
    const double a = e.axes.width / 2, b = e.axes.height / 2, t = e.angle_deg * CV_PI / 180.0;
    const double c = std::cos(t), s = std::sin(t), r = std::max(a, b) + 1;
    for (int y = std::max(0, (int)(e.centre.y - r)); y <= std::min(height - 1, (int)(e.centre.y + r)); ++y)
      for (int x = std::max(0, (int)(e.centre.x - r)); x <= std::min(width - 1, (int)(e.centre.x + r)); ++x) {
        const double dx = x - e.centre.x, dy = y - e.centre.y;
        const double u = dx * c + dy * s, v = -dx * s + dy * c;
        if (u * u / (a * a) + v * v / (b * b) <= 1.0) img.at<uint8_t>(y, x) = (uint8_t)foreground;
      }
  }
  return img;
}

RunResult::~RunResult() {
  for (GstStructure* s : messages) gst_structure_free(s);
}

RunResult run_pipeline(const std::string& description, const char* message_name, GstClockTime timeout) {
  RunResult result;
  GError* err = nullptr;
  GstElement* pipeline = gst_parse_launch(description.c_str(), &err);
  if (!pipeline || err) {
    result.error = std::string("parse: ") + (err ? err->message : "unknown");
    if (err) g_error_free(err);
    if (pipeline) gst_object_unref(pipeline);
    return result;
  }
  GstBus* bus = gst_element_get_bus(pipeline);
  if (gst_element_set_state(pipeline, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE && result.error.empty()) {
    // The error message on the bus says why.
  }
  const GstClockTime deadline = gst_util_get_timestamp() + timeout;
  for (;;) {
    const GstClockTime now = gst_util_get_timestamp();
    if (now >= deadline) {
      result.error = "timeout";
      break;
    }
    GstMessage* msg = gst_bus_timed_pop_filtered(
        bus, deadline - now, (GstMessageType)(GST_MESSAGE_EOS | GST_MESSAGE_ERROR | GST_MESSAGE_WARNING | GST_MESSAGE_ELEMENT));
    if (!msg) continue;
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_ERROR) {
      GError* e = nullptr;
      gchar* dbg = nullptr;
      gst_message_parse_error(msg, &e, &dbg);
      result.error = std::string(e ? e->message : "error") + (dbg ? std::string(" | ") + dbg : "");
      if (e) g_error_free(e);
      g_free(dbg);
      gst_message_unref(msg);
      break;
    }
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_WARNING) {
      GError* e = nullptr;
      gst_message_parse_warning(msg, &e, nullptr);
      result.warnings.push_back(e ? e->message : "warning");
      if (e) g_error_free(e);
      gst_message_unref(msg);
      continue;
    }
    if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS) {
      gst_message_unref(msg);
      break;
    }
    const GstStructure* s = gst_message_get_structure(msg);
    if (message_name && s && gst_structure_has_name(s, message_name)) result.messages.push_back(gst_structure_copy(s));
    gst_message_unref(msg);
  }
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(bus);
  gst_object_unref(pipeline);
  return result;
}

GstBuffer* run_chain(const std::string& description, const cv::Mat& frame) {
  GstHarness* h = gst_harness_new_parse(description.c_str());
  gst_harness_set_src_caps_str(h, (frame.type() == CV_16UC1 ? gray16_caps(frame.cols, frame.rows)
                                                              : gray8_caps(frame.cols, frame.rows))
                                      .c_str());
  EXPECT_EQ(gst_harness_push(h, buffer_from_mat(frame)), GST_FLOW_OK);
  GstBuffer* out = gst_harness_pull(h);
  gst_harness_teardown(h);
  return out;
}

std::string rice_plugin_filename() {
  GstPlugin* plugin = gst_registry_find_plugin(gst_registry_get(), "rice");
  if (!plugin) return "";
  std::string f = gst_plugin_get_filename(plugin) ? gst_plugin_get_filename(plugin) : "";
  gst_object_unref(plugin);
  return f;
}

}  // namespace rice_test

// gst_init before any test, and a check that the plugin under test is this
// build's and not a system-installed copy.
int main(int argc, char** argv) {
  gst_init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const char* expected_dir = g_getenv("RICE_EXPECTED_PLUGIN_DIR");
  const std::string file = rice_test::rice_plugin_filename();
  if (file.empty()) {
    fprintf(stderr, "the rice plugin is not in the registry (GST_PLUGIN_PATH_1_0=%s)\n",
            g_getenv("GST_PLUGIN_PATH_1_0") ? g_getenv("GST_PLUGIN_PATH_1_0") : "");
    return 1;
  }
  if (expected_dir && file.rfind(expected_dir, 0) != 0) {
    fprintf(stderr, "the rice plugin was loaded from %s, not from the build %s\n", file.c_str(), expected_dir);
    return 1;
  }
  return RUN_ALL_TESTS();
}
