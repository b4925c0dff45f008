/**
 * SECTION:element-ricesingles
 * @title: ricesingles
 *
 * Decides which objects found by ricesegment are single kernels, with the
 * Length-Width-Corner detector of thesis §4.2: an object longer than the
 * length limit, wider than the width limit, or with a perimeter pixel whose
 * corner-window neighbourhood is more than corner-threshold foreground (a
 * concave junction between two kernels) is "touching". Objects flagged by
 * ricesegment's post filters become "edge", "clump" or "dust". Lengths and
 * widths are in mm at the scale ricecalib attached, where each object lies.
 *
 * limits=learned (default): the length and width limits are learned from the
 * flow (lib/singles/singles_limits.h): 1.24 times the whole kernel's length and
 * 1.35 times its width (the thesis's 8.2 and 2.7 mm over its 6.6 x 2.0 mm
 * kernel), the whole kernel being the longest and the widest whole-kernel
 * mode (of a variety, or of a second kind of kernel in the lot) among the last
 * 2,000 corner-free objects. Until 200 such objects
 * have been seen, 12 x 4.5 mm (what whole rice of any variety can be).
 * limits=fixed: always max-length-mm and max-width-mm (the thesis's Exp. 4.4
 * values by default). The limits in use
 * travel with the frame (RiceFrame.singles_max_length_mm, ...) and ricebatch
 * reports them in every batch line.
 *
 * With thumbnails-location=DIR, every object is also written as a small
 * binary PNG into DIR/<status>/f<frame>_o<id>.png (thesis Exp. 4.8 and 5.4:
 * labelled sets are built by sorting such thumbnails), so that a person can
 * correct the labels by moving files between folders; rice-labels reads such
 * a folder back. A thumbnail is the object's mask drawn from its contour, not
 * its pixels, so it is the same 8-bit binary PNG from GRAY8 and GRAY16_LE
 * frames.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * gst-launch-1.0 ricesimsrc num-buffers=20 ! ricesegment ! ricesingles thumbnails-location=/tmp/thumbs ! fakesink
 * ]|
 */
#include "gstricesingles.h"

#include <glib/gstdio.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "common/rice-element.h"
#include "common/rice-settings.h"
#include "common/rice-stage.h"
#include "io/thumbnail_folder.h"
#include "meta/rice-frame-meta-impl.h"
#include "singles/lwc.h"
#include "singles/singles_limits.h"

GST_DEBUG_CATEGORY_STATIC(rice_singles_debug);
#define GST_CAT_DEFAULT rice_singles_debug

enum {
  PROP_0, PROP_MAX_LENGTH_MM, PROP_MAX_WIDTH_MM, PROP_CORNER_THRESHOLD, PROP_CORNER_WINDOW, PROP_LIMITS,
  PROP_THUMBNAILS_LOCATION
};

typedef enum { RICE_SINGLES_LIMITS_LEARNED = 0, RICE_SINGLES_LIMITS_FIXED = 1 } RiceSinglesLimits;

#define GST_TYPE_RICE_SINGLES_LIMITS (gst_rice_singles_limits_get_type())
static GType gst_rice_singles_limits_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {RICE_SINGLES_LIMITS_LEARNED, "Learned from the flow's whole kernels (12 x 4.5 mm until then)", "learned"},
        {RICE_SINGLES_LIMITS_FIXED, "max-length-mm and max-width-mm always (thesis §4.2)", "fixed"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceSinglesLimits", values));
  }
  return type;
}

// Copied once per frame (thumbnails-location is also checked in start()).
struct SinglesSettings {
  rice::LwcParams params;
  RiceSinglesLimits limits = RICE_SINGLES_LIMITS_LEARNED;
  std::string thumbnails_location;  // empty: no thumbnails
};

struct SinglesState {
  rice::SinglesLimitsEstimator limits;  // the flow's corner-free objects
};

struct _GstRiceSingles {
  GstRiceStage parent;
  SinglesSettings settings;  // under GST_OBJECT_LOCK
  std::unique_ptr<SinglesState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceSingles, gst_rice_singles, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricesingles, "ricesingles", GST_RANK_NONE, GST_TYPE_RICE_SINGLES);

static void gst_rice_singles_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceSingles* self = GST_RICE_SINGLES(object);
  GST_OBJECT_LOCK(self);
  rice::LwcParams& params = self->settings.params;
  switch (prop_id) {
    case PROP_MAX_LENGTH_MM: params.max_length_mm = g_value_get_double(value); break;
    case PROP_MAX_WIDTH_MM: params.max_width_mm = g_value_get_double(value); break;
    case PROP_CORNER_THRESHOLD: params.corner_threshold = g_value_get_double(value) / 100.0; break;
    case PROP_CORNER_WINDOW: {
      const int w = g_value_get_int(value);
      if (w != 0 && (w == 1 || w % 2 == 0)) {
        const int kept = params.corner_window;
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "corner-window",
                          "%d is not an odd size of 3 or more (the window needs a centre pixel and a ring around it; "
                          "0: by the scale; kept %d)",
                          w, kept);
        return;
      }
      params.corner_window = w;
      break;
    }
    case PROP_LIMITS: self->settings.limits = (RiceSinglesLimits)g_value_get_enum(value); break;
    case PROP_THUMBNAILS_LOCATION: {
      const gchar* location = g_value_get_string(value);
      self->settings.thumbnails_location = location ? location : "";
      break;
    }
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_singles_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceSingles* self = GST_RICE_SINGLES(object);
  GST_OBJECT_LOCK(self);
  const SinglesSettings& s = self->settings;
  switch (prop_id) {
    case PROP_MAX_LENGTH_MM: g_value_set_double(value, s.params.max_length_mm); break;
    case PROP_MAX_WIDTH_MM: g_value_set_double(value, s.params.max_width_mm); break;
    case PROP_CORNER_THRESHOLD: g_value_set_double(value, s.params.corner_threshold * 100.0); break;
    case PROP_CORNER_WINDOW: g_value_set_int(value, s.params.corner_window); break;
    case PROP_LIMITS: g_value_set_enum(value, s.limits); break;
    case PROP_THUMBNAILS_LOCATION:
      g_value_set_string(value, s.thumbnails_location.empty() ? nullptr : s.thumbnails_location.c_str());
      break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstFlowReturn gst_rice_singles_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceSingles* self = GST_RICE_SINGLES(stage);
  RiceFrame* frame = gst_rice_stage_require_frame(stage, buffer);
  if (!frame) return GST_FLOW_ERROR;
  const SinglesSettings settings = rice_settings_copy(self, self->settings);
  const rice::Calibration& calibration = gst_rice_stage_frame_calibration(stage, buffer);
  SinglesState& state = *self->state;

  // The limits learned from the frames before this one (the warm-up ones until then).
  const bool learning = settings.limits == RICE_SINGLES_LIMITS_LEARNED;
  const rice::LwcParams params = learning ? state.limits.lwc_params(settings.params) : settings.params;
  const bool learned = learning && state.limits.learned();
  guint singles = 0;
  try {
    for (guint i = 0; i < frame->n_objects; ++i) {
      RiceObject* o = &frame->objects[i];
      // Objects the post filters flagged keep their status; the others are decided here.
      if (o->status != RICE_OBJECT_STATUS_UNKNOWN && o->status != RICE_OBJECT_STATUS_SINGLE &&
          o->status != RICE_OBJECT_STATUS_TOUCHING)
        continue;
      const double pixels_per_mm = calibration.pixels_per_mm_at(cv::Point2d(o->centroid_x, o->centroid_y));
      const rice::LwcResult r = rice::detect_single(rice_frame_object_contour(frame, o), params, pixels_per_mm);
      if (r.corner_count == 0) state.limits.add(r.length_mm, r.width_mm);
      o->status = r.single ? RICE_OBJECT_STATUS_SINGLE : RICE_OBJECT_STATUS_TOUCHING;
      singles += r.single;
      GST_TRACE_OBJECT(self, "object %u: L %.2f mm W %.2f mm corners %d -> %s", o->id, r.length_mm, r.width_mm,
                       r.corner_count, r.single ? "single" : "touching");
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Singles detection failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  const std::string& thumbnails = settings.thumbnails_location;
  if (!thumbnails.empty()) {
    try {
      for (guint i = 0; i < frame->n_objects; ++i) {
        const RiceObject* o = &frame->objects[i];
        if (o->contour_length == 0) continue;
        rice::write_thumbnail(thumbnails, rice::to_string(rice_object_status(o)), frame->frame_index, o->id,
                              rice::thumbnail_mask(rice_frame_object_contour(frame, o)));
      }
    } catch (const std::exception& e) {
      GST_ELEMENT_ERROR(self, RESOURCE, WRITE, ("Could not write kernel thumbnails: %s", e.what()), (nullptr));
      return GST_FLOW_ERROR;
    }
  }
  frame->singles_max_length_mm = params.max_length_mm;
  frame->singles_max_width_mm = params.max_width_mm;
  frame->singles_limits_learned = learned;
  frame->stages |= RICE_STAGE_SINGLES;
  GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %u of %u objects single (limits %.2f x %.2f mm, %s)",
                 frame->frame_index, singles, frame->n_objects, params.max_length_mm, params.max_width_mm,
                 learned ? "learned" : "fixed");
  return GST_FLOW_OK;
}

// The thumbnails folder must exist (or be creatable) and be writable before the first frame.
static gboolean gst_rice_singles_start(GstBaseTransform* trans) {
  GstRiceSingles* self = GST_RICE_SINGLES(trans);
  GST_OBJECT_LOCK(self);
  const std::string location = self->settings.thumbnails_location;
  GST_OBJECT_UNLOCK(self);
  self->state = std::make_unique<SinglesState>();
  if (location.empty()) return TRUE;
  std::error_code ec;
  std::filesystem::create_directories(location, ec);
  if (ec || !std::filesystem::is_directory(location) || g_access(location.c_str(), W_OK) != 0) {
    GST_ELEMENT_ERROR(self, RESOURCE, OPEN_WRITE,
                      ("Cannot write kernel thumbnails into '%s': %s", location.c_str(),
                       ec ? ec.message().c_str() : "not a writable folder"),
                      ("thumbnails-location must name a folder this process can create and write"));
    return FALSE;
  }
  return TRUE;
}

static gboolean gst_rice_singles_stop(GstBaseTransform* trans) {
  GST_RICE_SINGLES(trans)->state.reset();
  return TRUE;
}

static void gst_rice_singles_finalize(GObject* object) {
  GstRiceSingles* self = GST_RICE_SINGLES(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_singles_parent_class)->finalize(object);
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
                          "Longer objects are touching kernels, with limits=fixed (thesis Exp. 4.4: 8.2)",
                          0.01, 1000.0, d.max_length_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_MAX_WIDTH_MM,
      g_param_spec_double("max-width-mm", "Maximum width (mm)",
                          "Wider objects are touching kernels, with limits=fixed (thesis Exp. 4.4: 2.7)",
                          0.01, 1000.0, d.max_width_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_CORNER_THRESHOLD,
      g_param_spec_double("corner-threshold", "Corner threshold (%)",
                          "Foreground share of a perimeter pixel's window above which it is a corner, in %",
                          1.0, 100.0, d.corner_threshold * 100.0, flags));
  g_object_class_install_property(
      gobject_class, PROP_CORNER_WINDOW,
      g_param_spec_int("corner-window", "Corner window (px)",
                       "Side of the square window slid along the perimeter, odd, in pixels; 0: by the object's scale, "
                       "the thesis's 7 px at 12 px/mm and coarser and the same 0.58 mm on finer frames (11 px at "
                       "20 px/mm)", 0, 101, d.corner_window, flags));
  g_object_class_install_property(
      gobject_class, PROP_LIMITS,
      g_param_spec_enum("limits", "Length and width limits",
                        "Length and width limits: learned from the flow, or fixed (max-length-mm, max-width-mm)",
                        GST_TYPE_RICE_SINGLES_LIMITS, RICE_SINGLES_LIMITS_LEARNED,
                        (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_SINGLES_LIMITS, (GstPluginAPIFlags)0);
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice single-kernel detection",
                                        "Filter/Analyzer/Video",
                                        "Marks each object single, touching, edge, clump or dust (LWC, thesis §4.2)",
                                        "rice-broken project");
  g_object_class_install_property(
      gobject_class, PROP_THUMBNAILS_LOCATION,
      g_param_spec_string("thumbnails-location", "Thumbnails folder",
                          "Folder for one binary PNG per object, DIR/<status>/f<frame>_o<id>.png (default none)",
                          nullptr,
                          (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));
  gobject_class->finalize = gst_rice_singles_finalize;
  GST_BASE_TRANSFORM_CLASS(klass)->start = gst_rice_singles_start;
  GST_BASE_TRANSFORM_CLASS(klass)->stop = gst_rice_singles_stop;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_singles_process;
  GST_DEBUG_CATEGORY_INIT(rice_singles_debug, "ricesingles", 0, "rice single-kernel detection");
}

static void gst_rice_singles_init(GstRiceSingles* self) { rice_members_construct(&self->settings, &self->state); }
