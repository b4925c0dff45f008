#include "rice-health-meta.h"

#include <gst/video/video.h>

namespace {

gboolean meta_init(GstMeta* meta, gpointer, GstBuffer*) {
  ((RiceHealthMeta*)meta)->health = nullptr;
  return TRUE;
}

void meta_free(GstMeta* meta, GstBuffer*) {
  RiceHealthMeta* m = (RiceHealthMeta*)meta;
  delete m->health;
  m->health = nullptr;
}

gboolean meta_transform(GstBuffer* dest, GstMeta* meta, GstBuffer*, GQuark type, gpointer) {
  const RiceHealthMeta* m = (const RiceHealthMeta*)meta;
  if (!m->health) return TRUE;
  if (!GST_META_TRANSFORM_IS_COPY(type)) return FALSE;  // dirt positions would no longer match the frame
  rice_buffer_set_health(dest, *m->health);
  return TRUE;
}

}  // namespace

GType rice_health_meta_api_get_type(void) {
  static GType type = 0;
  static const gchar* tags[] = {GST_META_TAG_VIDEO_STR, nullptr};
  if (g_once_init_enter(&type)) g_once_init_leave(&type, gst_meta_api_type_register(RICE_HEALTH_META_API_NAME, tags));
  return type;
}

const GstMetaInfo* rice_health_meta_get_info(void) {
  static const GstMetaInfo* info = nullptr;
  if (g_once_init_enter(&info)) {
    const GstMetaInfo* registered = gst_meta_register(rice_health_meta_api_get_type(), RICE_HEALTH_META_IMPL_NAME,
                                                      sizeof(RiceHealthMeta), meta_init, meta_free, meta_transform);
    g_once_init_leave(&info, registered);
  }
  return info;
}

void rice_buffer_set_health(GstBuffer* buffer, const rice::FrameHealth& health) {
  RiceHealthMeta* m = (RiceHealthMeta*)gst_buffer_get_meta(buffer, rice_health_meta_api_get_type());
  if (!m) m = (RiceHealthMeta*)gst_buffer_add_meta(buffer, rice_health_meta_get_info(), nullptr);
  delete m->health;
  m->health = new rice::FrameHealth(health);
}

const rice::FrameHealth* rice_buffer_get_health(GstBuffer* buffer) {
  const RiceHealthMeta* m = (const RiceHealthMeta*)gst_buffer_get_meta(buffer, rice_health_meta_api_get_type());
  return m ? m->health : nullptr;
}
