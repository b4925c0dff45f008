/* The grey plane of a mapped GRAY8 or GRAY16_LE frame as a cv::Mat view:
 * no copy, the plane's own stride (GUIDE: never assume stride = width).
 * GRAY16_LE is host order on the little-endian machines we build for. */
#pragma once

#include <gst/video/video.h>

#include <opencv2/core.hpp>

static_assert(G_BYTE_ORDER == G_LITTLE_ENDIAN, "GRAY16_LE frames are read as host-order CV_16UC1");

/* CV_16UC1 for GRAY16_LE, CV_8UC1 otherwise (the measuring caps allow only these two). */
inline cv::Mat rice_frame_grey_view(GstVideoFrame* frame) {
  const int type = GST_VIDEO_FRAME_FORMAT(frame) == GST_VIDEO_FORMAT_GRAY16_LE ? CV_16UC1 : CV_8UC1;
  return cv::Mat(GST_VIDEO_FRAME_HEIGHT(frame), GST_VIDEO_FRAME_WIDTH(frame), type,
                 GST_VIDEO_FRAME_PLANE_DATA(frame, 0), (size_t)GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0));
}
