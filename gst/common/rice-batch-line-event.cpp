#include "common/rice-batch-line-event.h"

GstEvent* rice_batch_line_event_new(const RiceBatchLine& line) {
  GstStructure* s =
      gst_structure_new(RICE_BATCH_LINE_EVENT_NAME, "batch", G_TYPE_UINT64, line.batch, "partial", G_TYPE_BOOLEAN,
                        (gboolean)line.partial, "json", G_TYPE_STRING, line.json.c_str(), nullptr);
  return gst_event_new_custom(GST_EVENT_CUSTOM_DOWNSTREAM, s);
}

bool rice_batch_line_event_parse(GstEvent* event, RiceBatchLine* line) {
  if (GST_EVENT_TYPE(event) != GST_EVENT_CUSTOM_DOWNSTREAM || !gst_event_has_name(event, RICE_BATCH_LINE_EVENT_NAME))
    return false;
  const GstStructure* s = gst_event_get_structure(event);
  const gchar* json = gst_structure_get_string(s, "json");
  guint64 batch = 0;
  gboolean partial = FALSE;
  if (!json || !gst_structure_get_uint64(s, "batch", &batch)) return false;
  gst_structure_get_boolean(s, "partial", &partial);
  line->batch = batch;
  line->partial = partial != FALSE;
  line->json = json;
  return true;
}
