/**
 * SECTION:element-ricesingles
 * @title: ricesingles
 *
 * Decides which objects found by ricesegment are single kernels, with the
 * Length-Width-Corner detector of thesis §4.2: an object longer than
 * max-length-mm, wider than max-width-mm, or with a perimeter pixel whose
 * corner-window neighbourhood is more than corner-threshold foreground (a
 * concave junction between two kernels) is "touching". Objects flagged by
 * ricesegment's post filters become "edge", "clump" or "dust".
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricesingles.h"

#include "common/rice-element.h"
#include "meta/rice-frame-meta-impl.h"
#include "singles/lwc.h"

GST_DEBUG_CATEGORY_STATIC(rice_singles_debug);
#define GST_CAT_DEFAULT rice_singles_debug

enum { PROP_0, PROP_MAX_LENGTH_MM, PROP_MAX_WIDTH_MM, PROP_CORNER_THRESHOLD, PROP_CORNER_WINDOW, PROP_PIXELS_PER_MM };

struct _GstRiceSingles {
  GstRiceStage parent;
  rice::LwcParams params;  // under GST_OBJECT_LOCK
};

G_DEFINE_TYPE(GstRiceSingles, gst_rice_singles, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricesingles, "ricesingles", GST_RANK_NONE, GST_TYPE_RICE_SINGLES);

static void gst_rice_singles_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceSingles* self = GST_RICE_SINGLES(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MAX_LENGTH_MM: self->params.max_length_mm = g_value_get_double(value); break;
    case PROP_MAX_WIDTH_MM: self->params.max_width_mm = g_value_get_double(value); break;
    case PROP_CORNER_THRESHOLD: self->params.corner_threshold = g_value_get_double(value) / 100.0; break;
    case PROP_CORNER_WINDOW: {
      const int w = g_value_get_int(value);
      if (w % 2 == 0) {
        const int kept = self->params.corner_window;
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "corner-window", "%d is even; the window needs a centre pixel (kept %d)", w, kept);
        return;
      }
      self->params.corner_window = w;
      break;
    }
    case PROP_PIXELS_PER_MM: self->params.pixels_per_mm = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_singles_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceSingles* self = GST_RICE_SINGLES(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MAX_LENGTH_MM: g_value_set_double(value, self->params.max_length_mm); break;
    case PROP_MAX_WIDTH_MM: g_value_set_double(value, self->params.max_width_mm); break;
    case PROP_CORNER_THRESHOLD: g_value_set_double(value, self->params.corner_threshold * 100.0); break;
    case PROP_CORNER_WINDOW: g_value_set_int(value, self->params.corner_window); break;
    case PROP_PIXELS_PER_MM: g_value_set_double(value, self->params.pixels_per_mm); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstFlowReturn gst_rice_singles_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceSingles* self = GST_RICE_SINGLES(stage);
  RiceFrame* frame = gst_rice_stage_require_frame(stage, buffer);
  if (!frame) return GST_FLOW_ERROR;
  GST_OBJECT_LOCK(self);
  const rice::LwcParams params = self->params;
  GST_OBJECT_UNLOCK(self);

  guint singles = 0;
  try {
    for (guint i = 0; i < frame->n_objects; ++i) {
      RiceObject* o = &frame->objects[i];
      // Objects the post filters flagged keep their status; the others are decided here.
      if (o->status != RICE_OBJECT_STATUS_UNKNOWN && o->status != RICE_OBJECT_STATUS_SINGLE &&
          o->status != RICE_OBJECT_STATUS_TOUCHING)
        continue;
      const rice::LwcResult r = rice::detect_single(rice_frame_object_contour(frame, o), params);
      o->status = r.single ? RICE_OBJECT_STATUS_SINGLE : RICE_OBJECT_STATUS_TOUCHING;
      singles += r.single;
      GST_TRACE_OBJECT(self, "object %u: L %.1f px W %.1f px corners %d -> %s", o->id, r.length_px, r.width_px,
                       r.corner_count, r.single ? "single" : "touching");
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Singles detection failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  frame->stages |= RICE_STAGE_SINGLES;
  GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %u of %u objects single", frame->frame_index, singles,
                 frame->n_objects);
  return GST_FLOW_OK;
}

static void gst_rice_singles_class_init(GstRiceSinglesClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->set_property = gst_rice_singles_set_property;
  gobject_class->get_property = gst_rice_singles_get_property;
  const rice::LwcParams d;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_MAX_LENGTH_MM,
      g_param_spec_double("max-length-mm", "Maximum length (mm)",
                          "Objects longer than this are touching kernels (thesis Exp. 4.4: 8.2 mm)", 0.01, 1000.0,
                          d.max_length_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_WIDTH_MM,
      g_param_spec_double("max-width-mm", "Maximum width (mm)",
                          "Objects wider than this are touching kernels (thesis Exp. 4.4: 2.7 mm)", 0.01, 1000.0,
                          d.max_width_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_CORNER_THRESHOLD,
      g_param_spec_double("corner-threshold", "Corner threshold (%)",
                          "A perimeter pixel whose window is more than this percentage foreground is a corner, and "
                          "an object with a corner is touching kernels (thesis Exp. 4.3: 75 %)",
                          1.0, 100.0, d.corner_threshold * 100.0, flags));
  g_object_class_install_property(
      gobject_class, PROP_CORNER_WINDOW,
      g_param_spec_int("corner-window", "Corner window (px)",
                       "Side of the square window slid along the perimeter, odd, in pixels (thesis §4.2: 7)", 3, 101,
                       d.corner_window, flags));
  g_object_class_install_property(
      gobject_class, PROP_PIXELS_PER_MM,
      g_param_spec_double("pixels-per-mm", "Pixels per mm",
                          "Scale used to turn max-length-mm and max-width-mm into pixels; the rough length needs no "
                          "calibration (thesis §4.2)",
                          0.01, 10000.0, d.pixels_per_mm, flags));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice single-kernel detection",
                                        "Filter/Analyzer/Video",
                                        "Marks each object single, touching, edge, clump or dust (LWC, thesis §4.2)",
                                        "rice-broken project");
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_singles_process;
  GST_DEBUG_CATEGORY_INIT(rice_singles_debug, "ricesingles", 0, "rice single-kernel detection");
}

static void gst_rice_singles_init(GstRiceSingles* self) { new (&self->params) rice::LwcParams(); }
