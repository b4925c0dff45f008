/**
 * SECTION:element-ricecalib
 * @title: ricecalib
 *
 * The owner of the chain's scale: the mapping from image pixels to
 * millimetres on the chute plane, attached to every frame, which every element
 * downstream that needs millimetres reads (ricesegment's area limits,
 * ricesingles' limits, ricelength, riceclassify's shape features). Camera
 * calibration for optical distortion and real-world units (thesis §3.1), in
 * two modes.
 *
 * mode=calibrate: looks for the dot-grid calibration target (§3.1.1: 1 mm dots
 * at 2 mm pitch by default) in each incoming frame; on the first frame where
 * the whole lattice is found it fits the chosen method (default PRM, the
 * thesis's recommendation), writes calibration-file, posts a
 * "rice-calibration" element message with the figures of merit of §3.1.5
 * before and after calibration, and ends the stream. If the stream ends
 * without a usable target, it posts an error saying what it found (how many
 * dots, which lattice) and writes nothing.
 *
 * mode=apply (default): with pixels-per-mm (and no calibration-file), attaches
 * that uniform scale to every buffer; with calibration-file, loads it at start
 * (refusing a missing, corrupt or other-version file, and frames of another
 * size than it was fitted for) and attaches it to every buffer; ricelength
 * downstream then maps each kernel's contour to millimetres before measuring
 * (§3.0.1: calibrate the contour, not the image). Setting both is an error.
 * Without ricecalib upstream the chain measures at 12 px/mm and warns once.
 *
 * The "rice-calibration" message (structure name "rice-calibration"): method
 * (string), calibration-file (string), width, height (int, frame size),
 * dots (uint: control points used), columns, rows (int: the lattice),
 * eps-sigma-um-before, eps-mu-um-before, eps-sigma-um-after, eps-mu-um-after
 * (double: §3.1.5 over all pairs of control points 12 mm apart, horizontal and
 * vertical together), the same per direction with suffixes -horizontal,
 * -vertical, -diagonal, and timestamp, stream-time, running-time (guint64 ns)
 * of the frame used. docs/calibration.md explains the figures.
 *
 * ## Example launch lines
 * |[
 * gst-launch-1.0 filesrc location=target.png ! pngdec ! videoconvert ! video/x-raw,format=GRAY8 ! imagefreeze num-buffers=1 ! ricecalib mode=calibrate method=prm calibration-file=chute.yaml ! fakesink
 * gst-launch-1.0 aravissrc camera-name=192.168.1.20 ! video/x-raw,format=GRAY8 ! ricecalib calibration-file=chute.yaml ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=report.jsonl ! fakesink
 * gst-launch-1.0 ricesimsrc pixels-per-mm=15 num-buffers=100 ! ricecalib pixels-per-mm=15 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricecalib.h"

#include <memory>
#include <optional>
#include <string>

#include <gst/video/video.h>
#include <opencv2/core.hpp>

#include "calib/calibration_file.h"
#include "common/rice-element.h"
#include "common/rice-frame-view.h"
#include "common/rice-settings.h"
#include "calib/calibration_fit.h"
#include "calib/calibration_target.h"
#include "meta/rice-calibration-meta.h"

GST_DEBUG_CATEGORY_STATIC(rice_calib_debug);
#define GST_CAT_DEFAULT rice_calib_debug

enum { PROP_0, PROP_MODE, PROP_METHOD, PROP_CALIBRATION_FILE, PROP_PIXELS_PER_MM, PROP_PITCH_MM, PROP_DOT_DIAMETER_MM };

typedef enum { RICE_CALIB_MODE_APPLY = 0, RICE_CALIB_MODE_CALIBRATE = 1 } RiceCalibMode;

#define GST_TYPE_RICE_CALIB_MODE (gst_rice_calib_mode_get_type())
static GType gst_rice_calib_mode_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {RICE_CALIB_MODE_APPLY, "Attach pixels-per-mm, or the calibration of calibration-file, to every buffer",
         "apply"},
        {RICE_CALIB_MODE_CALIBRATE, "Find the target, fit method, write calibration-file, end the stream",
         "calibrate"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceCalibMode", values));
  }
  return type;
}

#define GST_TYPE_RICE_CALIB_METHOD (gst_rice_calib_method_get_type())
static GType gst_rice_calib_method_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {(gint)rice::CalibrationMethod::prm,
         "PRM: third-degree polynomial surfaces (thesis eq. 3.3, 3.4; recommended in §3.1)", "prm"},
        {(gint)rice::CalibrationMethod::slse, "SLSE: smoothed lattice of scale estimates (thesis §3.1.3)", "slse"},
        {(gint)rice::CalibrationMethod::lse, "LSE: lattice of scale estimates (thesis §3.1.2)", "lse"},
        {(gint)rice::CalibrationMethod::bdm, "BDM: Brown's distortion model with intrinsics (thesis eq. 2.10, 2.11)",
         "bdm"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceCalibMethod", values));
  }
  return type;
}

struct CalibSettings {
  RiceCalibMode mode = RICE_CALIB_MODE_APPLY;
  rice::CalibrationMethod method = rice::CalibrationMethod::prm;
  std::string calibration_file;
  double pixels_per_mm = rice::kDefaultPixelsPerMm;
  bool pixels_per_mm_set = false;  // set by the user (an error beside calibration-file)
  rice::TargetParams target;
};

struct CalibState {
  CalibSettings settings;                       // copied once, in start(): no property changes while running
  std::optional<rice::Calibration> calibration; // apply: loaded; calibrate: fitted
  guint64 frames_tried = 0;
  std::string last_failure;  // why the latest frame gave no calibration
};

struct _GstRiceCalib {
  GstRiceStage parent;
  CalibSettings settings;  // under GST_OBJECT_LOCK
  std::unique_ptr<CalibState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceCalib, gst_rice_calib, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricecalib, "ricecalib", GST_RANK_NONE, GST_TYPE_RICE_CALIB);

static void gst_rice_calib_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceCalib* self = GST_RICE_CALIB(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MODE: self->settings.mode = (RiceCalibMode)g_value_get_enum(value); break;
    case PROP_METHOD: self->settings.method = (rice::CalibrationMethod)g_value_get_enum(value); break;
    case PROP_CALIBRATION_FILE: {
      const gchar* s = g_value_get_string(value);
      self->settings.calibration_file = s ? s : "";
      break;
    }
    case PROP_PIXELS_PER_MM:
      self->settings.pixels_per_mm = g_value_get_double(value);
      self->settings.pixels_per_mm_set = true;
      break;
    case PROP_PITCH_MM: self->settings.target.pitch_mm = g_value_get_double(value); break;
    case PROP_DOT_DIAMETER_MM: self->settings.target.dot_diameter_mm = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_calib_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceCalib* self = GST_RICE_CALIB(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_MODE: g_value_set_enum(value, self->settings.mode); break;
    case PROP_METHOD: g_value_set_enum(value, (gint)self->settings.method); break;
    case PROP_CALIBRATION_FILE:
      g_value_set_string(value, self->settings.calibration_file.empty() ? nullptr
                                                                        : self->settings.calibration_file.c_str());
      break;
    case PROP_PIXELS_PER_MM: g_value_set_double(value, self->settings.pixels_per_mm); break;
    case PROP_PITCH_MM: g_value_set_double(value, self->settings.target.pitch_mm); break;
    case PROP_DOT_DIAMETER_MM: g_value_set_double(value, self->settings.target.dot_diameter_mm); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static gboolean gst_rice_calib_start(GstBaseTransform* trans) {
  GstRiceCalib* self = GST_RICE_CALIB(trans);
  self->state = std::make_unique<CalibState>();
  CalibState& st = *self->state;
  st.settings = rice_settings_copy(self, self->settings);
  const CalibSettings& s = st.settings;
  if (s.mode == RICE_CALIB_MODE_CALIBRATE && s.calibration_file.empty()) {
    GST_ELEMENT_ERROR(self, RESOURCE, NOT_FOUND,
                      ("ricecalib mode=calibrate needs calibration-file: the file to write the calibration to"),
                      (nullptr));
    return FALSE;
  }
  if (s.mode == RICE_CALIB_MODE_APPLY && !s.calibration_file.empty() && s.pixels_per_mm_set) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS,
                      ("ricecalib has both pixels-per-mm (%g) and calibration-file (\"%s\"): set one. The file's "
                       "fitted calibration holds its own scale",
                       s.pixels_per_mm, s.calibration_file.c_str()),
                      (nullptr));
    return FALSE;
  }
  if (s.mode == RICE_CALIB_MODE_APPLY && s.calibration_file.empty()) {
    st.calibration = rice::Calibration::uniform(s.pixels_per_mm);
    GST_INFO_OBJECT(self, "uniform scale %g px/mm", s.pixels_per_mm);
    return TRUE;
  }
  if (s.mode == RICE_CALIB_MODE_APPLY) {
    try {
      st.calibration = rice::read_calibration_file(s.calibration_file);
    } catch (const std::exception& e) {
      GST_ELEMENT_ERROR(self, RESOURCE, READ, ("Cannot use calibration-file: %s", e.what()),
                        ("file \"%s\"", s.calibration_file.c_str()));
      return FALSE;
    }
    GST_INFO_OBJECT(self, "loaded %s calibration for %dx%d frames from %s",
                    rice::to_string(st.calibration->method()), st.calibration->image_size().width,
                    st.calibration->image_size().height, s.calibration_file.c_str());
  }
  return TRUE;
}

static gboolean gst_rice_calib_stop(GstBaseTransform* trans) {
  GST_RICE_CALIB(trans)->state.reset();
  return TRUE;
}

static void set_figures(GstStructure* s, const char* suffix, const rice::DirectionMerit& before,
                        const rice::DirectionMerit& after) {
  const std::string sb = std::string("eps-sigma-um-before") + suffix, mb = std::string("eps-mu-um-before") + suffix;
  const std::string sa = std::string("eps-sigma-um-after") + suffix, ma = std::string("eps-mu-um-after") + suffix;
  gst_structure_set(s, sb.c_str(), G_TYPE_DOUBLE, before.eps_sigma_um, mb.c_str(), G_TYPE_DOUBLE, before.eps_mu_um,
                    sa.c_str(), G_TYPE_DOUBLE, after.eps_sigma_um, ma.c_str(), G_TYPE_DOUBLE, after.eps_mu_um,
                    nullptr);
}

static void post_calibration_message(GstRiceCalib* self, GstBuffer* buffer, const rice::CalibrationFit& fit) {
  const rice::TargetDetection& d = fit.detection;
  const cv::Size size = fit.calibration.image_size();
  GstStructure* s = gst_structure_new(
      "rice-calibration", "method", G_TYPE_STRING, rice::to_string(fit.calibration.method()), "calibration-file",
      G_TYPE_STRING, self->state->settings.calibration_file.c_str(), "width", G_TYPE_INT, size.width, "height",
      G_TYPE_INT, size.height, "dots", G_TYPE_UINT, (guint)d.points.size(), "columns", G_TYPE_INT, d.columns, "rows",
      G_TYPE_INT, d.rows, nullptr);
  rice_structure_set_times(GST_BASE_TRANSFORM(self), s, GST_BUFFER_PTS(buffer));
  set_figures(s, "", fit.before.orthogonal, fit.after.orthogonal);
  set_figures(s, "-horizontal", fit.before.horizontal, fit.after.horizontal);
  set_figures(s, "-vertical", fit.before.vertical, fit.after.vertical);
  set_figures(s, "-diagonal", fit.before.diagonal, fit.after.diagonal);
  gst_element_post_message(GST_ELEMENT(self), gst_message_new_element(GST_OBJECT(self), s));
}

// mode=calibrate: one frame's attempt. Returns GST_FLOW_EOS once the file is written.
static GstFlowReturn calibrate_from(GstRiceCalib* self, GstBuffer* buffer) {
  CalibState& st = *self->state;
  if (st.calibration) return GST_FLOW_EOS;
  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &GST_VIDEO_FILTER(self)->in_info, buffer, GST_MAP_READ)) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map the frame for reading"), (nullptr));
    return GST_FLOW_ERROR;
  }
  ++st.frames_tried;
  rice::CalibrationFitParams fit_params;
  fit_params.method = st.settings.method;
  std::optional<rice::CalibrationFit> fit;
  try {
    fit = rice::fit_calibration(rice_frame_grey_view(&frame), st.settings.target, fit_params);
  } catch (const rice::TargetNotFound& e) {
    st.last_failure = e.what();
    GST_INFO_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %s", st.frames_tried, e.what());
  } catch (const std::exception& e) {
    st.last_failure = e.what();
    GST_WARNING_OBJECT(self, "frame %" G_GUINT64_FORMAT ": fit failed: %s", st.frames_tried, e.what());
  }
  gst_video_frame_unmap(&frame);
  if (!fit) return GST_FLOW_OK;

  try {
    rice::write_calibration_file(st.settings.calibration_file, fit->calibration, &fit->after);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, WRITE, ("Could not write calibration-file: %s", e.what()),
                      ("file \"%s\"", st.settings.calibration_file.c_str()));
    return GST_FLOW_ERROR;
  }
  st.calibration = fit->calibration;
  GST_INFO_OBJECT(self, "%s calibration from frame %" G_GUINT64_FORMAT " (%zu dots) written to %s",
                  rice::to_string(fit->calibration.method()), st.frames_tried, fit->detection.points.size(),
                  st.settings.calibration_file.c_str());
  post_calibration_message(self, buffer, *fit);
  return GST_FLOW_EOS;
}

static GstFlowReturn gst_rice_calib_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceCalib* self = GST_RICE_CALIB(stage);
  CalibState& st = *self->state;
  if (st.settings.mode == RICE_CALIB_MODE_CALIBRATE) return calibrate_from(self, buffer);

  if (!st.calibration) return GST_FLOW_ERROR;  // start() refused already
  rice_buffer_set_calibration(buffer, *st.calibration);
  return GST_FLOW_OK;
}

// mode=apply: frames of another size than the calibration's are refused when
// the caps are set, before the first frame.
static gboolean gst_rice_calib_set_info(GstVideoFilter* filter, GstCaps*, GstVideoInfo* in_info, GstCaps*,
                                        GstVideoInfo*) {
  GstRiceCalib* self = GST_RICE_CALIB(filter);
  if (!self->state) return TRUE;
  const CalibState& st = *self->state;
  if (st.settings.mode != RICE_CALIB_MODE_APPLY || !st.calibration) return TRUE;
  const cv::Size fitted = st.calibration->image_size();
  if (fitted.empty() || (fitted.width == GST_VIDEO_INFO_WIDTH(in_info) && fitted.height == GST_VIDEO_INFO_HEIGHT(in_info)))
    return TRUE;
  GST_ELEMENT_ERROR(self, STREAM, FORMAT,
                    ("calibration-file \"%s\" was fitted for %dx%d frames; these are %dx%d. Calibrate this camera "
                     "set-up again (ricecalib mode=calibrate)",
                     st.settings.calibration_file.c_str(), fitted.width, fitted.height, GST_VIDEO_INFO_WIDTH(in_info),
                     GST_VIDEO_INFO_HEIGHT(in_info)),
                    (nullptr));
  return FALSE;
}

static gboolean gst_rice_calib_sink_event(GstBaseTransform* trans, GstEvent* event) {
  GstRiceCalib* self = GST_RICE_CALIB(trans);
  const CalibState* st = self->state.get();
  if (GST_EVENT_TYPE(event) == GST_EVENT_EOS && st && st->settings.mode == RICE_CALIB_MODE_CALIBRATE &&
      !st->calibration) {
    if (st->frames_tried == 0)
      GST_ELEMENT_ERROR(self, STREAM, FAILED, ("No frame reached ricecalib: nothing calibrated, no file written"),
                        (nullptr));
    else
      GST_ELEMENT_ERROR(self, STREAM, FAILED,
                        ("No usable calibration target in %" G_GUINT64_FORMAT " frame(s), no file written: %s",
                         st->frames_tried, st->last_failure.c_str()),
                        (nullptr));
    gst_event_unref(event);
    return FALSE;
  }
  return GST_BASE_TRANSFORM_CLASS(gst_rice_calib_parent_class)->sink_event(trans, event);
}

static void gst_rice_calib_finalize(GObject* object) {
  GstRiceCalib* self = GST_RICE_CALIB(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_calib_parent_class)->finalize(object);
}

static void gst_rice_calib_class_init(GstRiceCalibClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->finalize = gst_rice_calib_finalize;
  gobject_class->set_property = gst_rice_calib_set_property;
  gobject_class->get_property = gst_rice_calib_get_property;
  const CalibSettings d;
  const GParamFlags rw = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  g_object_class_install_property(
      gobject_class, PROP_MODE,
      g_param_spec_enum("mode", "Mode",
                        "apply: attach the scale to every buffer; calibrate: fit the dot-grid target, write calibration-file, end the stream",
                        GST_TYPE_RICE_CALIB_MODE, d.mode, rw));
  g_object_class_install_property(
      gobject_class, PROP_METHOD,
      g_param_spec_enum("method", "Calibration method",
                        "Model fitted in mode=calibrate (in mode=apply the file names its model)",
                        GST_TYPE_RICE_CALIB_METHOD, (gint)d.method, rw));
  g_object_class_install_property(
      gobject_class, PROP_CALIBRATION_FILE,
      g_param_spec_string("calibration-file", "Calibration file",
                          "Fitted calibration file (YAML): read in mode=apply, written in mode=calibrate",
                          nullptr, rw));
  g_object_class_install_property(
      gobject_class, PROP_PIXELS_PER_MM,
      g_param_spec_double("pixels-per-mm", "Pixels per mm",
                          "Uniform scale on the chute plane, in px/mm (mode=apply without calibration-file)",
                          0.01, 10000.0, d.pixels_per_mm, rw));
  g_object_class_install_property(
      gobject_class, PROP_PITCH_MM,
      g_param_spec_double("pitch-mm", "Target pitch (mm)",
                          "Dot pitch of the calibration target, in mm (mode=calibrate)",
                          0.01, 1000.0, d.target.pitch_mm, rw));
  g_object_class_install_property(
      gobject_class, PROP_DOT_DIAMETER_MM,
      g_param_spec_double("dot-diameter-mm", "Target dot diameter (mm)",
                          "Diameter of the target's dots in mm (thesis §3.1.1: 1 mm); mode=calibrate", 0.01, 1000.0,
                          d.target.dot_diameter_mm, rw));
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_CALIB_MODE, (GstPluginAPIFlags)0);
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_CALIB_METHOD, (GstPluginAPIFlags)0);
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice camera calibration",
                                        "Filter/Analyzer/Video",
                                        "Fits a camera calibration from a dot-grid target (PRM, SLSE, LSE, BDM; "
                                        "thesis §3.1) or attaches one to every frame for calibrated lengths",
                                        "rice-broken project");
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  trans_class->start = gst_rice_calib_start;
  trans_class->stop = gst_rice_calib_stop;
  trans_class->sink_event = gst_rice_calib_sink_event;
  GST_VIDEO_FILTER_CLASS(klass)->set_info = gst_rice_calib_set_info;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_calib_process;
  GST_DEBUG_CATEGORY_INIT(rice_calib_debug, "ricecalib", 0, "rice camera calibration");
}

static void gst_rice_calib_init(GstRiceCalib* self) {
  rice_members_construct(&self->settings, &self->state);
}
