#include "rice-stage.h"

#include "common/rice-element.h"
#include "meta/rice-calibration-meta.h"
#include "meta/rice-frame-meta-impl.h"

struct GstRiceStagePrivate {
  gboolean warned_default_scale;  // posted the no-ricecalib warning
};

G_DEFINE_ABSTRACT_TYPE_WITH_PRIVATE(GstRiceStage, gst_rice_stage, GST_TYPE_VIDEO_FILTER);

static gboolean gst_rice_stage_sink_event(GstBaseTransform* trans, GstEvent* event) {
  if (!rice_element_check_caps_event(trans, event)) {
    gst_event_unref(event);
    return FALSE;
  }
  return GST_BASE_TRANSFORM_CLASS(gst_rice_stage_parent_class)->sink_event(trans, event);
}

static gboolean gst_rice_stage_query(GstBaseTransform* trans, GstPadDirection direction, GstQuery* query) {
  if (rice_element_answer_incompatible_caps_query(direction, query)) return TRUE;
  const gboolean answered = GST_BASE_TRANSFORM_CLASS(gst_rice_stage_parent_class)->query(trans, direction, query);
  if (answered) rice_element_extend_unfiltered_caps_answer(direction, query);
  return answered;
}

static gboolean gst_rice_stage_accept_caps(GstBaseTransform* trans, GstPadDirection direction, GstCaps* caps) {
  gboolean accepted = FALSE;
  if (rice_element_accept_any_raw_video(direction, caps, &accepted)) return accepted;
  return GST_BASE_TRANSFORM_CLASS(gst_rice_stage_parent_class)->accept_caps(trans, direction, caps);
}

static GstFlowReturn gst_rice_stage_transform_ip(GstBaseTransform* trans, GstBuffer* buffer) {
  GstRiceStage* stage = GST_RICE_STAGE(trans);
  if (!GST_VIDEO_FILTER(trans)->negotiated) {
    GST_ELEMENT_ERROR(trans, CORE, NEGOTIATION, ("%s received a buffer before caps", GST_ELEMENT_NAME(trans)),
                      (nullptr));
    return GST_FLOW_NOT_NEGOTIATED;
  }
  GstRiceStageClass* klass = GST_RICE_STAGE_GET_CLASS(stage);
  g_return_val_if_fail(klass->process != nullptr, GST_FLOW_ERROR);
  return klass->process(stage, buffer);
}

RiceFrame* gst_rice_stage_require_frame(GstRiceStage* stage, GstBuffer* buffer) {
  RiceFrame* frame = rice_buffer_get_writable_frame(buffer);
  if (!frame)
    GST_ELEMENT_ERROR(stage, STREAM, FORMAT,
                      ("%s needs the objects found by ricesegment: put ricesegment upstream of it",
                       GST_ELEMENT_NAME(stage)),
                      ("buffer %" GST_PTR_FORMAT " carries no RiceFrameMeta", buffer));
  return frame;
}

const rice::Calibration& gst_rice_stage_frame_calibration(GstRiceStage* stage, GstBuffer* buffer) {
  if (const rice::Calibration* c = rice_buffer_get_calibration(buffer)) return *c;
  GstRiceStagePrivate* priv = (GstRiceStagePrivate*)gst_rice_stage_get_instance_private(stage);
  if (!priv->warned_default_scale) {
    priv->warned_default_scale = TRUE;
    GST_ELEMENT_WARNING(stage, STREAM, FORMAT,
                        ("No ricecalib upstream: measuring at the default %g px/mm. Put ricecalib "
                         "pixels-per-mm=<your scale> (or calibration-file=<file>) first in the chain",
                         rice::kDefaultPixelsPerMm),
                        ("%s found no calibration on the buffer", GST_ELEMENT_NAME(stage)));
  }
  rice_buffer_set_calibration(buffer, rice::Calibration::uniform(rice::kDefaultPixelsPerMm));
  return *rice_buffer_get_calibration(buffer);
}

static void gst_rice_stage_class_init(GstRiceStageClass* klass) {
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  rice_element_class_add_measuring_pad_templates(GST_ELEMENT_CLASS(klass));
  trans_class->sink_event = gst_rice_stage_sink_event;
  trans_class->query = gst_rice_stage_query;
  trans_class->accept_caps = gst_rice_stage_accept_caps;
  trans_class->transform_ip = gst_rice_stage_transform_ip;
  trans_class->transform_ip_on_passthrough = FALSE;
  klass->process = nullptr;
}

static void gst_rice_stage_init(GstRiceStage* stage) {
  ((GstRiceStagePrivate*)gst_rice_stage_get_instance_private(stage))->warned_default_scale = FALSE;
  gst_base_transform_set_in_place(GST_BASE_TRANSFORM(stage), TRUE);
}
