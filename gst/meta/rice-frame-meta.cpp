#include "rice-frame-meta-impl.h"

#include <cmath>
#include <cstring>
#include <limits>

GST_DEFINE_MINI_OBJECT_TYPE(RiceFrame, rice_frame);

namespace {

void rice_frame_free(RiceFrame* f) {
  g_free(f->objects);
  g_free(f->contour_xy);
  g_free(f);
}

RiceFrame* rice_frame_alloc(guint n_objects, guint n_points);

RiceFrame* rice_frame_copy(const RiceFrame* src) {
  RiceFrame* f = rice_frame_alloc(src->n_objects, src->n_points);
  f->version = src->version;
  f->stages = src->stages;
  f->frame_index = src->frame_index;
  f->width = src->width;
  f->height = src->height;
  f->pixels_per_mm = src->pixels_per_mm;
  f->threshold_mm = src->threshold_mm;
  f->head_length_mm = src->head_length_mm;
  f->calibration_method = src->calibration_method;
  f->singles_max_length_mm = src->singles_max_length_mm;
  f->singles_max_width_mm = src->singles_max_width_mm;
  f->singles_limits_learned = src->singles_limits_learned;
  f->head_length_settled = src->head_length_settled;
  f->classes_by_length = src->classes_by_length;
  if (src->n_objects) std::memcpy(f->objects, src->objects, sizeof(RiceObject) * src->n_objects);
  if (src->n_points) std::memcpy(f->contour_xy, src->contour_xy, sizeof(gint32) * 2 * src->n_points);
  return f;
}

RiceFrame* rice_frame_alloc(guint n_objects, guint n_points) {
  RiceFrame* f = g_new0(RiceFrame, 1);
  gst_mini_object_init(GST_MINI_OBJECT_CAST(f), 0, rice_frame_get_type(),
                       (GstMiniObjectCopyFunction)rice_frame_copy, nullptr,
                       (GstMiniObjectFreeFunction)rice_frame_free);
  f->version = RICE_FRAME_VERSION;
  f->n_objects = n_objects;
  f->objects = n_objects ? g_new0(RiceObject, n_objects) : nullptr;
  f->n_points = n_points;
  f->contour_xy = n_points ? g_new(gint32, 2 * (gsize)n_points) : nullptr;
  return f;
}

gboolean meta_init(GstMeta* meta, gpointer, GstBuffer*) {
  ((RiceFrameMeta*)meta)->frame = nullptr;
  return TRUE;
}

void meta_free(GstMeta* meta, GstBuffer*) {
  RiceFrameMeta* m = (RiceFrameMeta*)meta;
  if (m->frame) rice_frame_unref(m->frame);
  m->frame = nullptr;
}

// The record of a scaled frame: image coordinates scale, millimetres do not.
RiceFrame* scaled_copy(const RiceFrame* src, double sx, double sy, gint width, gint height) {
  RiceFrame* f = rice_frame_copy(src);
  f->width = width;
  f->height = height;
  for (guint i = 0; i < f->n_objects; ++i) {
    RiceObject* o = &f->objects[i];
    o->bbox_x = (gint32)std::floor(o->bbox_x * sx);
    o->bbox_y = (gint32)std::floor(o->bbox_y * sy);
    o->bbox_width = (gint32)std::ceil(o->bbox_width * sx);
    o->bbox_height = (gint32)std::ceil(o->bbox_height * sy);
    o->centroid_x *= sx;
    o->centroid_y *= sy;
    o->area_px *= sx * sy;
    o->length_x0 *= sx;
    o->length_x1 *= sx;
    o->length_y0 *= sy;
    o->length_y1 *= sy;
  }
  for (guint i = 0; i < f->n_points; ++i) {
    f->contour_xy[2 * i] = (gint32)std::lround(f->contour_xy[2 * i] * sx);
    f->contour_xy[2 * i + 1] = (gint32)std::lround(f->contour_xy[2 * i + 1] * sy);
  }
  return f;
}

gboolean meta_transform(GstBuffer* dest, GstMeta* meta, GstBuffer*, GQuark type, gpointer data) {
  RiceFrameMeta* m = (RiceFrameMeta*)meta;
  if (!m->frame) return TRUE;
  if (GST_META_TRANSFORM_IS_COPY(type)) {
    // Copies share the record; a stage that modifies it makes it writable first.
    rice_buffer_set_frame(dest, rice_frame_ref(m->frame));
    return TRUE;
  }
  if (GST_VIDEO_META_TRANSFORM_IS_SCALE(type)) {
    GstVideoMetaTransform* t = (GstVideoMetaTransform*)data;
    const gint in_w = GST_VIDEO_INFO_WIDTH(t->in_info), in_h = GST_VIDEO_INFO_HEIGHT(t->in_info);
    const gint out_w = GST_VIDEO_INFO_WIDTH(t->out_info), out_h = GST_VIDEO_INFO_HEIGHT(t->out_info);
    if (in_w <= 0 || in_h <= 0) return FALSE;
    rice_buffer_set_frame(dest, scaled_copy(m->frame, (double)out_w / in_w, (double)out_h / in_h, out_w, out_h));
    return TRUE;
  }
  return FALSE;  // other transforms (crop, rotate, ...) would invalidate coordinates
}

}  // namespace

GType rice_frame_meta_api_get_type(void) {
  static GType type = 0;
  static const gchar* tags[] = {GST_META_TAG_VIDEO_STR, GST_META_TAG_VIDEO_SIZE_STR,
                                GST_META_TAG_VIDEO_ORIENTATION_STR, nullptr};
  if (g_once_init_enter(&type)) {
    GType t = gst_meta_api_type_register(RICE_FRAME_META_API_NAME, tags);
    g_once_init_leave(&type, t);
  }
  return type;
}

const GstMetaInfo* rice_frame_meta_get_info(void) {
  static const GstMetaInfo* info = nullptr;
  if (g_once_init_enter(&info)) {
    const GstMetaInfo* i = gst_meta_register(rice_frame_meta_api_get_type(), RICE_FRAME_META_IMPL_NAME,
                                             sizeof(RiceFrameMeta), meta_init, meta_free, meta_transform);
    g_once_init_leave(&info, i);
  }
  return info;
}

RiceFrame* rice_frame_new(guint64 frame_index, gint width, gint height,
                          const std::vector<rice::SegmentedObject>& objects) {
  size_t n_points = 0;
  for (const auto& o : objects) n_points += o.contour.size();
  RiceFrame* f = rice_frame_alloc((guint)objects.size(), (guint)n_points);
  f->stages = RICE_STAGE_SEGMENT;
  f->frame_index = frame_index;
  f->width = width;
  f->height = height;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  guint32 offset = 0;
  for (size_t i = 0; i < objects.size(); ++i) {
    const rice::SegmentedObject& s = objects[i];
    RiceObject* o = &f->objects[i];
    o->id = (guint32)i;
    o->status = RICE_OBJECT_STATUS_UNKNOWN;
    o->grain_class = RICE_GRAIN_CLASS_UNKNOWN;
    o->touches_edge = s.touches_edge ? 1 : 0;
    o->bbox_x = s.bbox.x;
    o->bbox_y = s.bbox.y;
    o->bbox_width = s.bbox.width;
    o->bbox_height = s.bbox.height;
    o->centroid_x = s.centroid_px.x;
    o->centroid_y = s.centroid_px.y;
    o->area_px = s.area_px;
    o->length_mm = o->width_mm = o->area_mm2 = o->p_broken = nan;
    o->length_x0 = o->length_y0 = o->length_x1 = o->length_y1 = nan;
    // §3.3.2 flags become statuses only where they are final; the rest is
    // for ricesingles to decide.
    switch (s.flag) {
      case rice::SegmentFlag::edge: o->status = RICE_OBJECT_STATUS_EDGE; break;
      case rice::SegmentFlag::clump: o->status = RICE_OBJECT_STATUS_CLUMP; break;
      case rice::SegmentFlag::dust: o->status = RICE_OBJECT_STATUS_DUST; break;
      case rice::SegmentFlag::kept: break;
    }
    o->contour_offset = offset;
    o->contour_length = (guint32)s.contour.size();
    for (const cv::Point& p : s.contour) {
      f->contour_xy[2 * offset] = p.x;
      f->contour_xy[2 * offset + 1] = p.y;
      ++offset;
    }
  }
  return f;
}

RiceFrameMeta* rice_buffer_set_frame(GstBuffer* buffer, RiceFrame* frame) {
  RiceFrameMeta* m = (RiceFrameMeta*)gst_buffer_get_meta(buffer, rice_frame_meta_api_get_type());
  if (!m) m = (RiceFrameMeta*)gst_buffer_add_meta(buffer, rice_frame_meta_get_info(), nullptr);
  if (m->frame) rice_frame_unref(m->frame);
  m->frame = frame;
  return m;
}

RiceFrame* rice_buffer_get_writable_frame(GstBuffer* buffer) {
  RiceFrameMeta* m = (RiceFrameMeta*)gst_buffer_get_meta(buffer, rice_frame_meta_api_get_type());
  if (!m || !m->frame) return nullptr;
  m->frame = (RiceFrame*)gst_mini_object_make_writable(GST_MINI_OBJECT_CAST(m->frame));
  return m->frame;
}

rice::ContourView rice_frame_object_contour(const RiceFrame* f, const RiceObject* o) {
  static_assert(sizeof(cv::Point) == 2 * sizeof(gint32), "cv::Point must be two 32-bit ints");
  if (o->contour_length == 0) return {};
  return rice::ContourView(reinterpret_cast<const cv::Point*>(f->contour_xy + 2 * (gsize)o->contour_offset),
                           o->contour_length);
}

rice::ObjectStatus rice_object_status(const RiceObject* o) {
  switch (o->status) {
    case RICE_OBJECT_STATUS_SINGLE: return rice::ObjectStatus::single;
    case RICE_OBJECT_STATUS_TOUCHING: return rice::ObjectStatus::touching;
    case RICE_OBJECT_STATUS_EDGE: return rice::ObjectStatus::edge;
    case RICE_OBJECT_STATUS_CLUMP: return rice::ObjectStatus::clump;
    case RICE_OBJECT_STATUS_DUST: return rice::ObjectStatus::dust;
    default: return rice::ObjectStatus::unknown;
  }
}

rice::GrainClass rice_object_class(const RiceObject* o) {
  switch (o->grain_class) {
    case RICE_GRAIN_CLASS_HEAD: return rice::GrainClass::head;
    case RICE_GRAIN_CLASS_BROKEN: return rice::GrainClass::broken;
    default: return rice::GrainClass::unknown;
  }
}

rice::ObjectRecord rice_object_record(const RiceFrame* f, const RiceObject* o, int64_t pts_ns) {
  rice::ObjectRecord r;
  r.frame = f->frame_index;
  r.pts_ns = pts_ns;
  r.id = o->id;
  r.x = o->centroid_x;
  r.y = o->centroid_y;
  r.status = rice_object_status(o);
  r.length_mm = o->length_mm;
  r.width_mm = o->width_mm;
  r.area_mm2 = o->area_mm2;
  r.grain_class = rice_object_class(o);
  r.p_broken = o->p_broken;
  return r;
}

void rice_buffer_sync_roi_metas(GstBuffer* buffer, const RiceFrame* f) {
  static GQuark rice_grain_quark = g_quark_from_static_string("rice-grain");
  gpointer state = nullptr;
  GstMeta* meta;
  while ((meta = gst_buffer_iterate_meta_filtered(buffer, &state, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE))) {
    if (((GstVideoRegionOfInterestMeta*)meta)->roi_type == rice_grain_quark) {
      gst_buffer_remove_meta(buffer, meta);
      state = nullptr;  // removing invalidates the iteration
    }
  }
  const double w = f->width > 0 ? f->width : 1, h = f->height > 0 ? f->height : 1;
  for (guint i = 0; i < f->n_objects; ++i) {
    const RiceObject* o = &f->objects[i];
    if (o->status != RICE_OBJECT_STATUS_SINGLE || std::isnan(o->length_mm)) continue;
    GstVideoRegionOfInterestMeta* roi = gst_buffer_add_video_region_of_interest_meta_id(
        buffer, rice_grain_quark, (guint)o->bbox_x, (guint)o->bbox_y, (guint)o->bbox_width, (guint)o->bbox_height);
    roi->id = (gint)o->id;
    const char* cls = o->grain_class == RICE_GRAIN_CLASS_BROKEN ? "broken"
                      : o->grain_class == RICE_GRAIN_CLASS_HEAD ? "head"
                                                                : "unknown";
    GstStructure* grain = gst_structure_new("rice-grain", "status", G_TYPE_STRING, "single", "length-mm",
                                            G_TYPE_DOUBLE, o->length_mm, "width-mm", G_TYPE_DOUBLE, o->width_mm,
                                            "area-mm2", G_TYPE_DOUBLE, o->area_mm2, "class", G_TYPE_STRING, cls,
                                            "p-broken", G_TYPE_DOUBLE, o->p_broken, nullptr);
    gst_video_region_of_interest_meta_add_param(roi, grain);
    const double confidence = std::isnan(o->p_broken) ? 1.0
                              : o->grain_class == RICE_GRAIN_CLASS_BROKEN ? o->p_broken
                                                                          : 1.0 - o->p_broken;
    GstStructure* detection = gst_structure_new(
        "detection", "x_min", G_TYPE_DOUBLE, o->bbox_x / w, "y_min", G_TYPE_DOUBLE, o->bbox_y / h, "x_max",
        G_TYPE_DOUBLE, (o->bbox_x + o->bbox_width) / w, "y_max", G_TYPE_DOUBLE, (o->bbox_y + o->bbox_height) / h,
        "confidence", G_TYPE_DOUBLE, confidence, "label_id", G_TYPE_INT,
        (int)(o->grain_class == RICE_GRAIN_CLASS_BROKEN), "label", G_TYPE_STRING, cls, nullptr);
    gst_video_region_of_interest_meta_add_param(roi, detection);
  }
}

namespace {
const gchar* truth_tags[] = {nullptr};
}

void rice_sim_truth_meta_register(void) {
  static gsize done = 0;
  if (g_once_init_enter(&done)) {
    gst_meta_register_custom("RiceSimTruthMeta", truth_tags, nullptr, nullptr, nullptr);
    g_once_init_leave(&done, 1);
  }
}

GstStructure* rice_buffer_add_sim_truth(GstBuffer* buffer) {
  rice_sim_truth_meta_register();
  GstCustomMeta* m = gst_buffer_add_custom_meta(buffer, "RiceSimTruthMeta");
  if (!m) return nullptr;
  GstStructure* s = gst_custom_meta_get_structure(m);
  gst_structure_set_name(s, "rice-sim-truth");
  return s;
}

const GstStructure* rice_buffer_get_sim_truth(GstBuffer* buffer) {
  rice_sim_truth_meta_register();
  GstCustomMeta* m = gst_buffer_get_custom_meta(buffer, "RiceSimTruthMeta");
  return m ? gst_custom_meta_get_structure(m) : nullptr;
}
