/**
 * SECTION:element-ricelength
 * @title: ricelength
 *
 * Measures each single kernel in millimetres: the PARALLELPRINCIPALAXIS length
 * of thesis §2.4 (eq. 2.21-2.22), the width along the minor axis, and the
 * area, using pixels-per-mm. Objects that are not single are left unmeasured.
 * Each measured kernel also becomes a GstVideoRegionOfInterestMeta of type
 * "rice-grain".
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength pixels-per-mm=12 ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricelength.h"

#include "length/kernel_measure.h"
#include "meta/rice-frame-meta-impl.h"

GST_DEBUG_CATEGORY_STATIC(rice_length_debug);
#define GST_CAT_DEFAULT rice_length_debug

enum { PROP_0, PROP_PIXELS_PER_MM };

struct _GstRiceLength {
  GstRiceStage parent;
  rice::KernelMeasureParams params;  // under GST_OBJECT_LOCK
};

G_DEFINE_TYPE(GstRiceLength, gst_rice_length, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricelength, "ricelength", GST_RANK_NONE, GST_TYPE_RICE_LENGTH);

static void gst_rice_length_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceLength* self = GST_RICE_LENGTH(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_PIXELS_PER_MM: self->params.pixels_per_mm = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_length_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceLength* self = GST_RICE_LENGTH(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_PIXELS_PER_MM: g_value_set_double(value, self->params.pixels_per_mm); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstFlowReturn gst_rice_length_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceLength* self = GST_RICE_LENGTH(stage);
  RiceFrame* frame = gst_rice_stage_require_frame(stage, buffer);
  if (!frame) return GST_FLOW_ERROR;
  if (!(frame->stages & RICE_STAGE_SINGLES)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("ricelength measures single kernels: put ricesingles upstream of it"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  GST_OBJECT_LOCK(self);
  const rice::KernelMeasureParams params = self->params;
  GST_OBJECT_UNLOCK(self);

  try {
    for (guint i = 0; i < frame->n_objects; ++i) {
      RiceObject* o = &frame->objects[i];
      if (o->status != RICE_OBJECT_STATUS_SINGLE || o->contour_length == 0) continue;
      const rice::KernelMeasure m = rice::measure_kernel(rice_frame_object_contour(frame, o), o->area_px, params);
      o->length_mm = m.length_mm;
      o->width_mm = m.width_mm;
      o->area_mm2 = m.area_mm2;
      o->length_x0 = m.length_end0.x;
      o->length_y0 = m.length_end0.y;
      o->length_x1 = m.length_end1.x;
      o->length_y1 = m.length_end1.y;
      GST_TRACE_OBJECT(self, "object %u: %.3f x %.3f mm", o->id, o->length_mm, o->width_mm);
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Length measurement failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  frame->pixels_per_mm = params.pixels_per_mm;
  frame->stages |= RICE_STAGE_LENGTH;
  rice_buffer_sync_roi_metas(buffer, frame);
  return GST_FLOW_OK;
}

static void gst_rice_length_class_init(GstRiceLengthClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->set_property = gst_rice_length_set_property;
  gobject_class->get_property = gst_rice_length_get_property;
  const rice::KernelMeasureParams d;
  g_object_class_install_property(
      gobject_class, PROP_PIXELS_PER_MM,
      g_param_spec_double("pixels-per-mm", "Pixels per mm",
                          "Image scale on the chute plane, in pixels per millimetre, used to turn pixel "
                          "measures into millimetres (12 at the thesis's set-up: 99 px for 8.2 mm)",
                          0.01, 10000.0, d.pixels_per_mm,
                          (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING)));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice kernel length", "Filter/Analyzer/Video",
                                        "Measures length, width and area of single kernels in mm "
                                        "(PARALLELPRINCIPALAXIS, thesis §2.4)",
                                        "rice-broken project");
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_length_process;
  GST_DEBUG_CATEGORY_INIT(rice_length_debug, "ricelength", 0, "rice kernel length");
}

static void gst_rice_length_init(GstRiceLength* self) { new (&self->params) rice::KernelMeasureParams(); }
