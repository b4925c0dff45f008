#include "rice-calibration-meta.h"

#include <gst/video/video.h>

namespace {

gboolean meta_init(GstMeta* meta, gpointer, GstBuffer*) {
  ((RiceCalibrationMeta*)meta)->calibration = nullptr;
  return TRUE;
}

void meta_free(GstMeta* meta, GstBuffer*) {
  RiceCalibrationMeta* m = (RiceCalibrationMeta*)meta;
  delete m->calibration;
  m->calibration = nullptr;
}

gboolean meta_transform(GstBuffer* dest, GstMeta* meta, GstBuffer*, GQuark type, gpointer data) {
  const RiceCalibrationMeta* m = (const RiceCalibrationMeta*)meta;
  if (!m->calibration) return TRUE;
  if (GST_META_TRANSFORM_IS_COPY(type)) {
    rice_buffer_set_calibration(dest, *m->calibration);
    return TRUE;
  }
  if (GST_VIDEO_META_TRANSFORM_IS_SCALE(type)) {
    const GstVideoMetaTransform* t = (const GstVideoMetaTransform*)data;
    const gint in_w = GST_VIDEO_INFO_WIDTH(t->in_info), in_h = GST_VIDEO_INFO_HEIGHT(t->in_info);
    const gint out_w = GST_VIDEO_INFO_WIDTH(t->out_info), out_h = GST_VIDEO_INFO_HEIGHT(t->out_info);
    if (in_w <= 0 || in_h <= 0 || out_w <= 0 || out_h <= 0) return FALSE;
    rice_buffer_set_calibration(dest, m->calibration->scaled((double)out_w / in_w, (double)out_h / in_h));
    return TRUE;
  }
  return FALSE;  // crop, rotate, ...: the calibration would no longer describe the frame
}

}  // namespace

GType rice_calibration_meta_api_get_type(void) {
  static GType type = 0;
  static const gchar* tags[] = {GST_META_TAG_VIDEO_STR, GST_META_TAG_VIDEO_SIZE_STR,
                                GST_META_TAG_VIDEO_ORIENTATION_STR, nullptr};
  if (g_once_init_enter(&type)) {
    GType t = gst_meta_api_type_register(RICE_CALIBRATION_META_API_NAME, tags);
    g_once_init_leave(&type, t);
  }
  return type;
}

const GstMetaInfo* rice_calibration_meta_get_info(void) {
  static const GstMetaInfo* info = nullptr;
  if (g_once_init_enter(&info)) {
    const GstMetaInfo* i = gst_meta_register(rice_calibration_meta_api_get_type(), RICE_CALIBRATION_META_IMPL_NAME,
                                             sizeof(RiceCalibrationMeta), meta_init, meta_free, meta_transform);
    g_once_init_leave(&info, i);
  }
  return info;
}

void rice_buffer_set_calibration(GstBuffer* buffer, const rice::Calibration& calibration) {
  RiceCalibrationMeta* m =
      (RiceCalibrationMeta*)gst_buffer_get_meta(buffer, rice_calibration_meta_api_get_type());
  if (!m) m = (RiceCalibrationMeta*)gst_buffer_add_meta(buffer, rice_calibration_meta_get_info(), nullptr);
  delete m->calibration;
  m->calibration = new rice::Calibration(calibration);
}

const rice::Calibration* rice_buffer_get_calibration(GstBuffer* buffer) {
  const RiceCalibrationMeta* m =
      (const RiceCalibrationMeta*)gst_buffer_get_meta(buffer, rice_calibration_meta_api_get_type());
  return m ? m->calibration : nullptr;
}
