#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_SINGLES (gst_rice_singles_get_type())
G_DECLARE_FINAL_TYPE(GstRiceSingles, gst_rice_singles, GST, RICE_SINGLES, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricesingles);
G_END_DECLS
