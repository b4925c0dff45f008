#pragma once

#include <gst/base/gstpushsrc.h>

G_BEGIN_DECLS
#define GST_TYPE_RICE_SIM_SRC (gst_rice_sim_src_get_type())
G_DECLARE_FINAL_TYPE(GstRiceSimSrc, gst_rice_sim_src, GST, RICE_SIM_SRC, GstPushSrc)
GST_ELEMENT_REGISTER_DECLARE(ricesimsrc);
G_END_DECLS
