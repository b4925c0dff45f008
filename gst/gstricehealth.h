#pragma once

#include "common/rice-stage.h"

G_BEGIN_DECLS
#define GST_TYPE_RICE_HEALTH (gst_rice_health_get_type())
G_DECLARE_FINAL_TYPE(GstRiceHealth, gst_rice_health, GST, RICE_HEALTH, GstRiceStage)
GST_ELEMENT_REGISTER_DECLARE(ricehealth);
G_END_DECLS
