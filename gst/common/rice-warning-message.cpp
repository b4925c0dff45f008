#include "rice-warning-message.h"

#include "rice-element.h"

RiceWarningMessages rice_warning_messages(GstBaseTransform* trans, GstDebugCategory* category,
                                          const rice::WarningChange& c, RiceWarningPlace place, guint64 index,
                                          GstClockTime ts) {
  const char* unit = place == RiceWarningPlace::batch ? "batch" : "frame";
  const char* doc = place == RiceWarningPlace::batch ? "docs/reports.md, \"Warnings\"" : "docs/health.md";
  RiceWarningMessages m;
  if (c.started) {
    GST_CAT_WARNING_OBJECT(category, trans, "%s %" G_GUINT64_FORMAT ": %s started: %s", unit, index, c.code.c_str(),
                           c.message.c_str());
    GError* error = g_error_new_literal(GST_STREAM_ERROR, GST_STREAM_ERROR_FAILED, c.message.c_str());
    gchar* debug = g_strdup_printf("code=%s %s=%" G_GUINT64_FORMAT " (%s)", c.code.c_str(), unit, index, doc);
    m.warning = gst_message_new_warning(GST_OBJECT(trans), error, debug);
    g_error_free(error);
    g_free(debug);
  } else {
    GST_CAT_INFO_OBJECT(category, trans, "%s %" G_GUINT64_FORMAT ": %s ended", unit, index, c.code.c_str());
  }
  GstStructure* s = gst_structure_new("rice-warning", "code", G_TYPE_STRING, c.code.c_str(), "state", G_TYPE_STRING,
                                      c.started ? "started" : "ended", "message", G_TYPE_STRING, c.message.c_str(),
                                      unit, G_TYPE_UINT64, index, nullptr);
  rice_structure_set_times(trans, s, ts);
  m.element = gst_message_new_element(GST_OBJECT(trans), s);
  return m;
}
