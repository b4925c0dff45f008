/**
 * SECTION:element-ricehealth
 * @title: ricehealth
 *
 * Self-checks of the rig, frame by frame (lib/health, docs/health.md): the
 * background level and its drift, the kernels' brightness against the start
 * (light_drift), objects that stay at the same place (glass_dirt, with their
 * positions), the width of the kernels' edges (focus_drift), kernels per frame
 * and their touching share (feed_dense; no_kernels when the flow stops), and
 * gaps in the frame counter or timestamps (frame_drops).
 *
 * Every buffer leaves with the figures attached (RiceHealthMeta); ricebatch
 * copies the latest into each batch line ("health") and adds the conditions
 * seen during the batch to its "warnings". Each condition is posted when it
 * starts (a GStreamer warning and an element message "rice-warning" with
 * state "started") and when it ends ("rice-warning", state "ended"), with the
 * frame it happened on. Place it after ricesingles (it reads the singles'
 * pixels), before ricebatch.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=600 fault=dim-light fault-start-frame=300 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricehealth ! ricebatch batch-seconds=5 report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricehealth.h"

#include <memory>

#include "common/rice-frame-view.h"
#include "common/rice-settings.h"
#include "common/rice-warning-message.h"
#include "meta/rice-frame-meta-impl.h"
#include "meta/rice-health-meta.h"
#include "stats/warning_tracker.h"

GST_DEBUG_CATEGORY_STATIC(rice_health_debug);
#define GST_CAT_DEFAULT rice_health_debug

enum {
  PROP_0, PROP_MAX_LIGHT_DRIFT, PROP_MAX_EDGE_WIDTH_RATIO, PROP_MAX_TOUCHING_SHARE, PROP_NO_KERNELS_FRAMES,
  PROP_MAX_DROPPED_FRAMES, PROP_DROP_WINDOW_FRAMES, PROP_DIRT_WINDOW_FRAMES, PROP_DIRT_MIN_PRESENCE,
  PROP_REFERENCE_KERNELS
};

// Copied once, in start(): no property changes while running.
struct HealthSettings {
  rice::RigHealthParams checks;
};

struct HealthState {
  std::unique_ptr<rice::RigHealth> health;
  rice::WarningTracker conditions;
  guint64 frames = 0;
};

struct _GstRiceHealth {
  GstRiceStage parent;
  HealthSettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<HealthState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceHealth, gst_rice_health, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricehealth, "ricehealth", GST_RANK_NONE, GST_TYPE_RICE_HEALTH);

static void gst_rice_health_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceHealth* self = GST_RICE_HEALTH(object);
  GST_OBJECT_LOCK(self);
  rice::RigHealthParams& p = self->settings.checks;
  switch (prop_id) {
    case PROP_MAX_LIGHT_DRIFT: p.max_light_drift = g_value_get_double(value); break;
    case PROP_MAX_EDGE_WIDTH_RATIO: p.max_edge_width_ratio = g_value_get_double(value); break;
    case PROP_MAX_TOUCHING_SHARE: p.max_touching_share = g_value_get_double(value); break;
    case PROP_NO_KERNELS_FRAMES: p.no_kernels_frames = g_value_get_uint(value); break;
    case PROP_MAX_DROPPED_FRAMES: p.max_dropped_frames = g_value_get_uint(value); break;
    case PROP_DROP_WINDOW_FRAMES: p.gaps.window_frames = g_value_get_uint(value); break;
    case PROP_DIRT_WINDOW_FRAMES: p.static_objects.window_frames = g_value_get_double(value); break;
    case PROP_DIRT_MIN_PRESENCE: p.static_objects.min_presence = g_value_get_double(value); break;
    case PROP_REFERENCE_KERNELS:
      p.brightness.reference_samples = p.edge.reference_samples = g_value_get_uint(value);
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_health_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceHealth* self = GST_RICE_HEALTH(object);
  GST_OBJECT_LOCK(self);
  const rice::RigHealthParams& p = self->settings.checks;
  switch (prop_id) {
    case PROP_MAX_LIGHT_DRIFT: g_value_set_double(value, p.max_light_drift); break;
    case PROP_MAX_EDGE_WIDTH_RATIO: g_value_set_double(value, p.max_edge_width_ratio); break;
    case PROP_MAX_TOUCHING_SHARE: g_value_set_double(value, p.max_touching_share); break;
    case PROP_NO_KERNELS_FRAMES: g_value_set_uint(value, (guint)p.no_kernels_frames); break;
    case PROP_MAX_DROPPED_FRAMES: g_value_set_uint(value, (guint)p.max_dropped_frames); break;
    case PROP_DROP_WINDOW_FRAMES: g_value_set_uint(value, (guint)p.gaps.window_frames); break;
    case PROP_DIRT_WINDOW_FRAMES: g_value_set_double(value, p.static_objects.window_frames); break;
    case PROP_DIRT_MIN_PRESENCE: g_value_set_double(value, p.static_objects.min_presence); break;
    case PROP_REFERENCE_KERNELS: g_value_set_uint(value, (guint)p.brightness.reference_samples); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static gboolean gst_rice_health_start(GstBaseTransform* trans) {
  GstRiceHealth* self = GST_RICE_HEALTH(trans);
  const HealthSettings settings = rice_settings_copy(self, self->settings);
  try {
    auto st = std::make_unique<HealthState>();
    st->health = std::make_unique<rice::RigHealth>(settings.checks);
    self->state = std::move(st);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Invalid health settings: %s", e.what()), (nullptr));
    return FALSE;
  }
  return TRUE;
}

static gboolean gst_rice_health_stop(GstBaseTransform* trans) {
  GST_RICE_HEALTH(trans)->state.reset();
  return TRUE;
}

// A condition's start (a GStreamer warning and a "rice-warning" message) or end (the message only).
static void post_condition_changes(GstRiceHealth* self, const std::vector<rice::WarningChange>& changes,
                                   guint64 frame, GstClockTime ts) {
  for (const rice::WarningChange& c : changes) {
    const RiceWarningMessages m =
        rice_warning_messages(GST_BASE_TRANSFORM(self), GST_CAT_DEFAULT, c, RiceWarningPlace::frame, frame, ts);
    if (m.warning) gst_element_post_message(GST_ELEMENT(self), m.warning);
    gst_element_post_message(GST_ELEMENT(self), m.element);
  }
}

static GstFlowReturn gst_rice_health_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceHealth* self = GST_RICE_HEALTH(stage);
  HealthState* st = self->state.get();
  RiceFrameMeta* meta = (RiceFrameMeta*)gst_buffer_get_meta(buffer, rice_frame_meta_api_get_type());
  if (!meta || !meta->frame || !(meta->frame->stages & RICE_STAGE_SINGLES)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT,
                      ("ricehealth needs the singles found by ricesingles: put ricesegment ! ricesingles upstream"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  const RiceFrame* frame = meta->frame;
  GstVideoFrame video;
  if (!gst_video_frame_map(&video, &GST_VIDEO_FILTER(self)->in_info, buffer, GST_MAP_READ)) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map the frame for reading"), (nullptr));
    return GST_FLOW_ERROR;
  }
  rice::HealthFrameInput in;
  in.gray = rice_frame_grey_view(&video);
  in.frame_index = st->frames++;
  in.counter = GST_BUFFER_OFFSET_IS_VALID(buffer) ? (int64_t)GST_BUFFER_OFFSET(buffer) : -1;
  in.pts_ns = GST_BUFFER_PTS_IS_VALID(buffer) ? (int64_t)GST_BUFFER_PTS(buffer) : -1;
  in.duration_ns = GST_BUFFER_DURATION_IS_VALID(buffer) ? (int64_t)GST_BUFFER_DURATION(buffer) : -1;
  in.objects.reserve(frame->n_objects);
  for (guint i = 0; i < frame->n_objects; ++i) {
    const RiceObject* o = &frame->objects[i];
    rice::HealthObject h;
    h.status = rice_object_status(o);
    h.bbox = cv::Rect(o->bbox_x, o->bbox_y, o->bbox_width, o->bbox_height);
    h.centroid_px = cv::Point2d(o->centroid_x, o->centroid_y);
    h.area_px = o->area_px;
    h.contour = rice_frame_object_contour(frame, o);
    in.objects.push_back(h);
  }
  rice::FrameHealth health;
  try {
    health = st->health->update(in);
  } catch (const std::exception& e) {
    gst_video_frame_unmap(&video);
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Health checks failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  gst_video_frame_unmap(&video);
  GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": brightness %.1f (x%.3f), edge %.2f px (x%.3f), %.1f kernels, "
                 "touching %.2f, %zu static%s",
                 health.frame, health.kernel_brightness, health.kernel_brightness_ratio, health.edge_width_px,
                 health.edge_width_ratio, health.kernels_per_frame, health.touching_share, health.glass_dirt.size(),
                 health.glass_dirt.empty() ? "" : cv::format(" (first at %.1f, %.1f)", health.glass_dirt[0].x, health.glass_dirt[0].y).c_str());
  rice_buffer_set_health(buffer, health);
  post_condition_changes(self, st->conditions.update(health.warnings), health.frame, GST_BUFFER_PTS(buffer));
  return GST_FLOW_OK;
}

static gboolean gst_rice_health_sink_event(GstBaseTransform* trans, GstEvent* event) {
  GstRiceHealth* self = GST_RICE_HEALTH(trans);
  if (GST_EVENT_TYPE(event) == GST_EVENT_EOS && self->state)  // the stream is over: every condition ends with it
    post_condition_changes(self, self->state->conditions.end_all(),
                           self->state->frames ? self->state->frames - 1 : 0, GST_CLOCK_TIME_NONE);
  return GST_BASE_TRANSFORM_CLASS(gst_rice_health_parent_class)->sink_event(trans, event);
}

static void gst_rice_health_finalize(GObject* object) {
  GstRiceHealth* self = GST_RICE_HEALTH(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_health_parent_class)->finalize(object);
}

static void gst_rice_health_class_init(GstRiceHealthClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  gobject_class->set_property = gst_rice_health_set_property;
  gobject_class->get_property = gst_rice_health_get_property;
  gobject_class->finalize = gst_rice_health_finalize;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  const rice::RigHealthParams d;
  g_object_class_install_property(
      gobject_class, PROP_MAX_LIGHT_DRIFT,
      g_param_spec_double("max-light-drift", "Light drift limit",
                          "light_drift when the kernels' brightness drifts from its start by this share",
                          0.01, 0.99, d.max_light_drift, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_EDGE_WIDTH_RATIO,
      g_param_spec_double("max-edge-width-ratio", "Edge width limit",
                          "focus_drift when the kernels' edge width grows by this factor over its start",
                          1.01, 10.0, d.max_edge_width_ratio, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_TOUCHING_SHARE,
      g_param_spec_double("max-touching-share", "Touching share limit",
                          "feed_dense when the smoothed share of touching kernels exceeds this",
                          0.01, 0.99, d.max_touching_share, flags));
  g_object_class_install_property(
      gobject_class, PROP_NO_KERNELS_FRAMES,
      g_param_spec_uint("no-kernels-frames", "Frames without kernels",
                        "no_kernels after this many frames in a row without a kernel", 1, G_MAXUINT,
                        (guint)d.no_kernels_frames, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_DROPPED_FRAMES,
      g_param_spec_uint("max-dropped-frames", "Dropped frames allowed",
                        "frame_drops when more frames than this are lost within drop-window-frames", 0,
                        G_MAXUINT, (guint)d.max_dropped_frames, flags));
  g_object_class_install_property(
      gobject_class, PROP_DROP_WINDOW_FRAMES,
      g_param_spec_uint("drop-window-frames", "Drop window (frames)",
                        "Frames received over which lost frames count towards frame_drops",
                        1, 1000000, (guint)d.gaps.window_frames, flags));
  g_object_class_install_property(
      gobject_class, PROP_DIRT_WINDOW_FRAMES,
      g_param_spec_double("dirt-window-frames", "Dirt window (frames)",
                          "Smoothing, in frames, of how often each place holds an object (glass_dirt)", 1.0, 100000.0,
                          d.static_objects.window_frames, flags));
  g_object_class_install_property(
      gobject_class, PROP_DIRT_MIN_PRESENCE,
      g_param_spec_double("dirt-min-presence", "Dirt presence",
                          "glass_dirt where a place holds an object in this share of recent frames", 0.01,
                          1.0, d.static_objects.min_presence, flags));
  g_object_class_install_property(
      gobject_class, PROP_REFERENCE_KERNELS,
      g_param_spec_uint("reference-kernels", "Reference kernels",
                        "Single kernels whose mean brightness and edge width are the start's",
                        1, G_MAXUINT, (guint)d.brightness.reference_samples, flags));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice rig self-checks", "Filter/Analyzer/Video",
                                        "Checks the rig frame by frame: light, focus, dirt on the glass, feed "
                                        "density and dropped frames",
                                        "rice-broken project");
  trans_class->start = gst_rice_health_start;
  trans_class->stop = gst_rice_health_stop;
  trans_class->sink_event = gst_rice_health_sink_event;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_health_process;
  GST_DEBUG_CATEGORY_INIT(rice_health_debug, "ricehealth", 0, "rice rig self-checks");
}

static void gst_rice_health_init(GstRiceHealth* self) {
  rice_members_construct(&self->settings, &self->state);
}
