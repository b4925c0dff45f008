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
                      ("%s accepts only video/x-raw,format=" RICE_MEASURING_FORMATS
                       " (monochrome 8-bit); got %s. Put videoconvert before it, or set the camera "
                       "to Mono8.",
                       GST_ELEMENT_NAME(trans), got),
                      (nullptr));
    g_free(got);
  }
  return ok;
}

void rice_element_warn_on_incompatible_caps_query(GstBaseTransform* trans, GstPadDirection direction,
                                                  GstQuery* query) {
  if (direction != GST_PAD_SINK || GST_QUERY_TYPE(query) != GST_QUERY_CAPS) return;
  GstCaps* filter = nullptr;
  gst_query_parse_caps(query, &filter);
  if (!filter || gst_caps_is_any(filter) || gst_caps_is_empty(filter)) return;
  GstCaps* accepted = gst_caps_from_string(RICE_MEASURING_CAPS);
  if (!gst_caps_can_intersect(filter, accepted)) {
    gchar* offered = gst_caps_to_string(filter);
    GST_ELEMENT_WARNING(trans, CORE, NEGOTIATION,
                        ("%s accepts only video/x-raw,format=" RICE_MEASURING_FORMATS
                         " (monochrome 8-bit); upstream offers %s",
                         GST_ELEMENT_NAME(trans), offered),
                        (nullptr));
    g_free(offered);
  }
  gst_caps_unref(accepted);
}
