#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_CLASSIFY (gst_rice_classify_get_type())
G_DECLARE_FINAL_TYPE(GstRiceClassify, gst_rice_classify, GST, RICE_CLASSIFY, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(riceclassify);
G_END_DECLS
