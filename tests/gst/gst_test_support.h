// Helpers for the element tests: GRAY8 and GRAY16_LE buffers drawn with OpenCV, and the
// isolated plugin registry check.
#pragma once

#include <gst/check/gstharness.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "meta/rice-frame-meta.h"

namespace rice_test {

inline std::string gray8_caps(int width, int height, int fps = 20) {
  return "video/x-raw,format=GRAY8,width=" + std::to_string(width) + ",height=" + std::to_string(height) +
         ",framerate=" + std::to_string(fps) + "/1";
}

inline std::string gray16_caps(int width, int height, int fps = 20) {
  return "video/x-raw,format=GRAY16_LE,width=" + std::to_string(width) + ",height=" + std::to_string(height) +
         ",framerate=" + std::to_string(fps) + "/1";
}

// A GRAY8 (CV_8UC1) or GRAY16_LE (CV_16UC1) buffer with GStreamer's default
// stride (rows padded to 4 bytes), filled from a cv::Mat of the same size.
inline GstBuffer* buffer_from_mat(const cv::Mat& gray, GstClockTime pts = 0) {
  GstVideoInfo info;
  gst_video_info_set_format(&info, gray.type() == CV_16UC1 ? GST_VIDEO_FORMAT_GRAY16_LE : GST_VIDEO_FORMAT_GRAY8,
                            gray.cols, gray.rows);
  GstBuffer* buf = gst_buffer_new_allocate(nullptr, GST_VIDEO_INFO_SIZE(&info), nullptr);
  GstVideoFrame frame;
  gst_video_frame_map(&frame, &info, buf, GST_MAP_WRITE);
  auto* dst = static_cast<guint8*>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0));
  const int stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
  for (int y = 0; y < gray.rows; ++y) {
    const size_t row_bytes = gray.cols * gray.elemSize();
    std::memcpy(dst + static_cast<size_t>(y) * stride, gray.ptr(y), row_bytes);
    std::memset(dst + static_cast<size_t>(y) * stride + row_bytes, 0xA5, stride - row_bytes);  // poison padding
  }
  gst_video_frame_unmap(&frame);
  GST_BUFFER_PTS(buf) = pts;
  GST_BUFFER_DURATION(buf) = GST_SECOND / 20;
  return buf;
}

// Dark frame with bright filled ellipses (centre, full axes in px, angle in degrees).
struct Ellipse {
  cv::Point2d centre;
  cv::Size2d axes;
  double angle_deg;
};
cv::Mat draw_ellipses(int width, int height, const std::vector<Ellipse>& ellipses, int background = 15,
                      int foreground = 200);

inline const RiceFrame* frame_of(GstBuffer* buf) {
  RiceFrameMeta* m = gst_buffer_get_rice_frame_meta(buf);
  return m ? m->frame : nullptr;
}

// Count of objects of a status.
inline unsigned count_status(const RiceFrame* f, RiceObjectStatus status) {
  unsigned n = 0;
  for (guint i = 0; i < f->n_objects; ++i) n += f->objects[i].status == status;
  return n;
}

// Runs a gst-launch description until EOS or error; returns the error text
// ("" on success) and collects element messages named message_name.
struct RunResult {
  std::string error;
  std::vector<GstStructure*> messages;  // owned
  std::vector<std::string> warnings;
  ~RunResult();
};
RunResult run_pipeline(const std::string& description, const char* message_name = nullptr,
                       GstClockTime timeout = 120 * GST_SECOND);

// Pushes one frame through a launch description in a GstHarness (caps from the
// frame's size) and returns the output buffer.
GstBuffer* run_chain(const std::string& description, const cv::Mat& frame);

// Path of the file the "rice" plugin was loaded from.
std::string rice_plugin_filename();

}  // namespace rice_test
