#pragma once

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS
#define GST_TYPE_RICE_OVERLAY (gst_rice_overlay_get_type())
G_DECLARE_FINAL_TYPE(GstRiceOverlay, gst_rice_overlay, GST, RICE_OVERLAY, GstVideoFilter)
GST_ELEMENT_REGISTER_DECLARE(riceoverlay);
G_END_DECLS
