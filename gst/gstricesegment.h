#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_SEGMENT (gst_rice_segment_get_type())
G_DECLARE_FINAL_TYPE(GstRiceSegment, gst_rice_segment, GST, RICE_SEGMENT, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricesegment);
G_END_DECLS
