/* The rig's health figures of a frame (rice::FrameHealth, lib/health/rig_health.h),
 * attached by ricehealth and read by ricebatch, which copies the latest into
 * every batch line (docs/reports.md, "Health").
 *
 * Plugin-side and not installed: it holds a C++ struct. Copies of the buffer
 * copy it; other transforms (scale, crop) drop it, since the dirt positions
 * are in the frame's pixels. */
#pragma once

#include <gst/gst.h>

#include "health/rig_health.h"

#define RICE_HEALTH_META_API_NAME "RiceHealthMetaAPI"
#define RICE_HEALTH_META_IMPL_NAME "RiceHealthMeta"

struct RiceHealthMeta {
  GstMeta meta;
  rice::FrameHealth* health;  // owned
};

GType rice_health_meta_api_get_type(void);
const GstMetaInfo* rice_health_meta_get_info(void);

/* Attaches a copy of health to buffer (writable), replacing any there. */
void rice_buffer_set_health(GstBuffer* buffer, const rice::FrameHealth& health);

/* The buffer's health figures, or NULL when no ricehealth ran upstream. */
const rice::FrameHealth* rice_buffer_get_health(GstBuffer* buffer);
