/* The messages of a condition's start or end, the same for ricebatch (batch
 * warnings, docs/reports.md "Warnings") and ricehealth (rig conditions,
 * docs/health.md): a start is a GStreamer warning (the condition's sentence,
 * debug "code=CODE batch=N" or "code=CODE frame=N" and the doc that explains
 * it) and an element message "rice-warning" with state "started"; an end is
 * the "rice-warning" message with state "ended". The message carries code,
 * state, message, then "batch" or "frame", then the times of ts. */
#pragma once

#include <gst/base/gstbasetransform.h>

#include <vector>

#include "stats/warning_tracker.h"

/* What the change is counted in: the batch it showed in, or the frame. */
enum class RiceWarningPlace { batch, frame };

/* The messages of one change, in the order to post them: the GStreamer
 * warning (started only; else null), then the "rice-warning" message. The
 * change is also logged in category, as a warning when it starts. */
struct RiceWarningMessages {
  GstMessage* warning = nullptr;
  GstMessage* element = nullptr;
};
RiceWarningMessages rice_warning_messages(GstBaseTransform* trans, GstDebugCategory* category,
                                          const rice::WarningChange& change, RiceWarningPlace place, guint64 index,
                                          GstClockTime ts);
