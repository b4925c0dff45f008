#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_BATCH (gst_rice_batch_get_type())
G_DECLARE_FINAL_TYPE(GstRiceBatch, gst_rice_batch, GST, RICE_BATCH, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricebatch);
G_END_DECLS
