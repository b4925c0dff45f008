/**
 * SECTION:element-riceclassify
 * @title: riceclassify
 *
 * Classifies each measured kernel as head or broken by the length rule of
 * thesis §4.1: broken when its length is below tau, where tau is
 * broken-threshold-mm if set, else three quarters of head-length-mm. The
 * posterior p_broken of the length rule is 1 or 0.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify head-length-mm=6.6 ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstriceclassify.h"

#include "classify/length_rule.h"
#include "meta/rice-frame-meta-impl.h"

GST_DEBUG_CATEGORY_STATIC(rice_classify_debug);
#define GST_CAT_DEFAULT rice_classify_debug

enum { PROP_0, PROP_HEAD_LENGTH_MM, PROP_BROKEN_THRESHOLD_MM };

struct _GstRiceClassify {
  GstRiceStage parent;
  rice::LengthRuleParams params;  // under GST_OBJECT_LOCK
};

G_DEFINE_TYPE(GstRiceClassify, gst_rice_classify, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(riceclassify, "riceclassify", GST_RANK_NONE, GST_TYPE_RICE_CLASSIFY);

static void gst_rice_classify_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_HEAD_LENGTH_MM: self->params.head_length_mm = g_value_get_double(value); break;
    case PROP_BROKEN_THRESHOLD_MM: self->params.broken_threshold_mm = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_classify_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_HEAD_LENGTH_MM: g_value_set_double(value, self->params.head_length_mm); break;
    case PROP_BROKEN_THRESHOLD_MM: g_value_set_double(value, self->params.broken_threshold_mm); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstFlowReturn gst_rice_classify_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(stage);
  RiceFrame* frame = gst_rice_stage_require_frame(stage, buffer);
  if (!frame) return GST_FLOW_ERROR;
  if (!(frame->stages & RICE_STAGE_LENGTH)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("riceclassify needs measured kernels: put ricelength upstream of it"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  GST_OBJECT_LOCK(self);
  const rice::LengthRuleParams params = self->params;
  GST_OBJECT_UNLOCK(self);

  for (guint i = 0; i < frame->n_objects; ++i) {
    RiceObject* o = &frame->objects[i];
    if (o->status != RICE_OBJECT_STATUS_SINGLE) continue;
    const rice::GrainClass c = rice::classify_by_length(o->length_mm, params);
    o->grain_class = c == rice::GrainClass::broken ? RICE_GRAIN_CLASS_BROKEN
                     : c == rice::GrainClass::head ? RICE_GRAIN_CLASS_HEAD
                                                   : RICE_GRAIN_CLASS_UNKNOWN;
    // The length rule is certain of its own decision.
    o->p_broken = c == rice::GrainClass::unknown ? o->p_broken : (c == rice::GrainClass::broken ? 1.0 : 0.0);
  }
  frame->threshold_mm = params.threshold_mm();
  frame->stages |= RICE_STAGE_CLASSIFY;
  rice_buffer_sync_roi_metas(buffer, frame);
  return GST_FLOW_OK;
}

static void gst_rice_classify_class_init(GstRiceClassifyClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->set_property = gst_rice_classify_set_property;
  gobject_class->get_property = gst_rice_classify_get_property;
  const rice::LengthRuleParams d;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_HEAD_LENGTH_MM,
      g_param_spec_double("head-length-mm", "Head-kernel length (mm)",
                          "Mean length of a whole kernel of the variety; tau is three quarters of it "
                          "(thesis §4.1) unless broken-threshold-mm is set",
                          0.1, 100.0, d.head_length_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_BROKEN_THRESHOLD_MM,
      g_param_spec_double("broken-threshold-mm", "Broken threshold tau (mm)",
                          "Kernels shorter than this are broken; 0 means 0.75 x head-length-mm (thesis §4.1)", 0.0,
                          100.0, d.broken_threshold_mm, flags));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice kernel classification",
                                        "Filter/Analyzer/Video",
                                        "Classifies measured kernels as head or broken by the length rule (thesis "
                                        "§4.1)",
                                        "rice-broken project");
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_classify_process;
  GST_DEBUG_CATEGORY_INIT(rice_classify_debug, "riceclassify", 0, "rice kernel classification");
}

static void gst_rice_classify_init(GstRiceClassify* self) { new (&self->params) rice::LengthRuleParams(); }
