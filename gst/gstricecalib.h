#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_CALIB (gst_rice_calib_get_type())
G_DECLARE_FINAL_TYPE(GstRiceCalib, gst_rice_calib, GST, RICE_CALIB, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricecalib);
G_END_DECLS
