#include "rice-element.h"

#include <gst/base/gstbasetransform.h>

void rice_element_class_add_measuring_pad_templates(GstElementClass* klass) {
  GstCaps* caps = gst_caps_from_string(RICE_MEASURING_CAPS);
  gst_element_class_add_pad_template(klass, gst_pad_template_new("sink", GST_PAD_SINK, GST_PAD_ALWAYS, caps));
  gst_element_class_add_pad_template(klass, gst_pad_template_new("src", GST_PAD_SRC, GST_PAD_ALWAYS, caps));
  gst_caps_unref(caps);
}

gboolean rice_element_check_caps_event(GstBaseTransform* trans, GstEvent* event) {
  if (GST_EVENT_TYPE(event) != GST_EVENT_CAPS) return TRUE;
  GstCaps* caps = nullptr;
  gst_event_parse_caps(event, &caps);
  GstCaps* accepted = gst_caps_from_string(RICE_MEASURING_CAPS);
  const gboolean ok = caps && gst_caps_can_intersect(caps, accepted);
  gst_caps_unref(accepted);
  if (!ok) {
    gchar* got = caps ? gst_caps_to_string(caps) : g_strdup("(none)");
    GST_ELEMENT_ERROR(trans, CORE, NEGOTIATION,
                      ("%s accepts only video/x-raw,format=GRAY8 (monochrome 8-bit) or "
                       "video/x-raw,format=GRAY16_LE (monochrome 10 to 16 bits, little-endian); got %s. "
                       "Set the camera to Mono8, Mono12 or Mono16, or put videoconvert before it.",
                       GST_ELEMENT_NAME(trans), got),
                      (nullptr));
    g_free(got);
  }
  return ok;
}

gboolean rice_element_answer_incompatible_caps_query(GstPadDirection direction, GstQuery* query) {
  if (direction != GST_PAD_SINK || GST_QUERY_TYPE(query) != GST_QUERY_CAPS) return FALSE;
  GstCaps* filter = nullptr;
  gst_query_parse_caps(query, &filter);
  if (!filter || gst_caps_is_any(filter) || gst_caps_is_empty(filter)) return FALSE;
  GstCaps* accepted = gst_caps_from_string(RICE_MEASURING_CAPS);
  const gboolean compatible = gst_caps_can_intersect(filter, accepted);
  gst_caps_unref(accepted);
  if (compatible) return FALSE;
  GstCaps* raw = gst_caps_from_string("video/x-raw");
  GstCaps* answer = gst_caps_intersect(filter, raw);
  gst_caps_unref(raw);
  if (gst_caps_is_empty(answer)) {  // not raw video at all: refuse as usual
    gst_caps_unref(answer);
    return FALSE;
  }
  gst_query_set_caps_result(query, answer);
  gst_caps_unref(answer);
  return TRUE;
}

void rice_element_extend_unfiltered_caps_answer(GstPadDirection /*direction*/, GstQuery* query) {
  if (GST_QUERY_TYPE(query) != GST_QUERY_CAPS) return;
  GstCaps* filter = nullptr;
  gst_query_parse_caps(query, &filter);
  if (filter) return;
  GstCaps* answer = nullptr;
  gst_query_parse_caps_result(query, &answer);
  if (!answer || gst_caps_is_any(answer)) return;  // empty too: colour upstream empties the default answer
  GstCaps* extended = gst_caps_copy(answer);
  extended = gst_caps_merge(extended, gst_caps_from_string("video/x-raw"));
  gst_query_set_caps_result(query, extended);
  gst_caps_unref(extended);
}

gboolean rice_element_accept_any_raw_video(GstPadDirection direction, GstCaps* caps, gboolean* accepted) {
  if (direction != GST_PAD_SINK || !caps || gst_caps_is_empty(caps)) return FALSE;
  const GstStructure* s = gst_caps_get_structure(caps, 0);
  if (!gst_structure_has_name(s, "video/x-raw")) return FALSE;
  *accepted = TRUE;
  return TRUE;
}

void rice_structure_set_times(GstBaseTransform* trans, GstStructure* structure, GstClockTime ts) {
  gst_structure_set(structure, "timestamp", G_TYPE_UINT64, (guint64)ts, "stream-time", G_TYPE_UINT64,
                    (guint64)gst_segment_to_stream_time(&trans->segment, GST_FORMAT_TIME, ts), "running-time",
                    G_TYPE_UINT64, (guint64)gst_segment_to_running_time(&trans->segment, GST_FORMAT_TIME, ts),
                    nullptr);
}
