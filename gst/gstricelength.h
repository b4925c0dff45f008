#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_LENGTH (gst_rice_length_get_type())
G_DECLARE_FINAL_TYPE(GstRiceLength, gst_rice_length, GST, RICE_LENGTH, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricelength);
G_END_DECLS
