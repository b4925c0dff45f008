/**
 * SECTION:element-ricelength
 * @title: ricelength
 *
 * Measures each single kernel in millimetres: its length under one of the
 * seven definitions of thesis §2.4 / §3.4 (property definition, default the
 * Feret length, ROTATINGCALIPERS; thesis §3.4 recommends PARALLELPRINCIPALAXIS,
 * eq. 2.21-2.22, and docs/length.md says why ours differs), the
 * width along the minor axis, the area (eq. 4.13) and the perimeter.
 * Objects that are not single are left unmeasured (NaN).
 *
 * The boundary is found to sub-pixel precision in the grey frame by default
 * (property boundary; docs/length.md measures both models). Each kernel's
 * contour is mapped to millimetres through the calibration ricecalib attached
 * to the frame (thesis §3.0.1: calibrate the contour, not the image): a
 * uniform scale (ricecalib pixels-per-mm) or a fitted one (calibration-file).
 * Without ricecalib upstream the scale is 12 px/mm, with one warning.
 * docs/length.md compares the definitions on simulated kernels.
 * (riceclassify, the last stage to change a kernel, turns each measured
 * kernel into a GstVideoRegionOfInterestMeta.)
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength definition=parallel-principal-axis ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricelength.h"

#include <limits>

#include "common/rice-enum.h"
#include "common/rice-frame-view.h"
#include "common/rice-settings.h"
#include "common/rice-stage.h"
#include "length/kernel_measure.h"
#include "meta/rice-frame-meta-impl.h"

static_assert((int)rice::CalibrationMethod::uniform == RICE_CALIBRATION_UNIFORM &&
                  (int)rice::CalibrationMethod::prm == RICE_CALIBRATION_PRM &&
                  (int)rice::CalibrationMethod::lse == RICE_CALIBRATION_LSE &&
                  (int)rice::CalibrationMethod::slse == RICE_CALIBRATION_SLSE &&
                  (int)rice::CalibrationMethod::bdm == RICE_CALIBRATION_BDM,
              "RiceCalibrationMethod mirrors rice::CalibrationMethod");

GST_DEBUG_CATEGORY_STATIC(rice_length_debug);
#define GST_CAT_DEFAULT rice_length_debug

enum { PROP_0, PROP_DEFINITION, PROP_BOUNDARY };

#define GST_TYPE_RICE_LENGTH_DEFINITION (gst_rice_length_definition_get_type())

/* The length definitions as a GEnum; values are those of rice::LengthDefinition. */
static GType gst_rice_length_definition_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    g_once_init_leave(&type, rice_enum_register("GstRiceLengthDefinition", rice::all_length_definitions(),
                                                rice::to_string, rice::thesis_name, rice::summary));
  }
  return type;
}

#define GST_TYPE_RICE_LENGTH_BOUNDARY (gst_rice_length_boundary_get_type())

/* The boundary models as a GEnum; values are those of rice::BoundaryModel. */
static GType gst_rice_length_boundary_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {(gint)rice::BoundaryModel::subpixel,
         "Sub-pixel edge: each boundary point moved to the grey-level edge before measuring", "subpixel"},
        {(gint)rice::BoundaryModel::pixel_squares,
         "Pixel squares: the object as the union of its pixels (the thesis's measure)", "pixel-squares"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceLengthBoundary", values));
  }
  return type;
}

// Copied once per frame.
struct LengthSettings {
  rice::KernelMeasureParams measure;
};

// No State: ricelength keeps nothing from one frame to the next.
struct _GstRiceLength {
  GstRiceStage parent;
  LengthSettings settings;  // under GST_OBJECT_LOCK
};

G_DEFINE_TYPE(GstRiceLength, gst_rice_length, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricelength, "ricelength", GST_RANK_NONE, GST_TYPE_RICE_LENGTH);

static void gst_rice_length_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceLength* self = GST_RICE_LENGTH(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_DEFINITION: self->settings.measure.definition = (rice::LengthDefinition)g_value_get_enum(value); break;
    case PROP_BOUNDARY: self->settings.measure.boundary = (rice::BoundaryModel)g_value_get_enum(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_length_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceLength* self = GST_RICE_LENGTH(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_DEFINITION: g_value_set_enum(value, (gint)self->settings.measure.definition); break;
    case PROP_BOUNDARY: g_value_set_enum(value, (gint)self->settings.measure.boundary); break;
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
  const rice::KernelMeasureParams params = rice_settings_copy(self, self->settings).measure;

  const rice::Calibration& calibration = gst_rice_stage_frame_calibration(stage, buffer);
  GstVideoFrame video;
  if (!gst_video_frame_map(&video, &GST_VIDEO_FILTER(self)->in_info, buffer, GST_MAP_READ)) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map the frame for reading"), (nullptr));
    return GST_FLOW_ERROR;
  }
  const cv::Mat gray = rice_frame_grey_view(&video);
  bool ok = true;
  try {
    for (guint i = 0; i < frame->n_objects; ++i) {
      RiceObject* o = &frame->objects[i];
      if (o->status != RICE_OBJECT_STATUS_SINGLE || o->contour_length == 0) {
        o->perimeter_mm = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const rice::KernelMeasure m =
          rice::measure_kernel(gray, rice_frame_object_contour(frame, o), o->area_px, params, calibration);
      o->length_mm = m.length_mm;
      o->width_mm = m.width_mm;
      o->area_mm2 = m.area_mm2;
      o->perimeter_mm = m.perimeter_mm;
      o->length_x0 = m.length_end0.x;
      o->length_y0 = m.length_end0.y;
      o->length_x1 = m.length_end1.x;
      o->length_y1 = m.length_end1.y;
      GST_TRACE_OBJECT(self, "object %u: %.3f x %.3f mm (%s, %s)", o->id, o->length_mm, o->width_mm,
                       rice::to_string(params.definition), rice::to_string(calibration.method()));
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Length measurement failed: %s", e.what()), (nullptr));
    ok = false;
  }
  gst_video_frame_unmap(&video);
  if (!ok) return GST_FLOW_ERROR;
  // The scale at the frame centre: the figure appliances read; the measures used the whole calibration.
  frame->pixels_per_mm = calibration.pixels_per_mm_at(cv::Point2d((frame->width - 1) / 2.0, (frame->height - 1) / 2.0));
  frame->calibration_method = (guint32)calibration.method();
  frame->stages |= RICE_STAGE_LENGTH;
  return GST_FLOW_OK;
}

static void gst_rice_length_finalize(GObject* object);

static void gst_rice_length_class_init(GstRiceLengthClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->set_property = gst_rice_length_set_property;
  gobject_class->get_property = gst_rice_length_get_property;
  gobject_class->finalize = gst_rice_length_finalize;
  const rice::KernelMeasureParams d;
  g_object_class_install_property(
      gobject_class, PROP_DEFINITION,
      g_param_spec_enum("definition", "Length definition",
                        "Length definition that gives length-mm (thesis §2.4)",
                        GST_TYPE_RICE_LENGTH_DEFINITION, (gint)d.definition,
                        (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING)));
  g_object_class_install_property(
      gobject_class, PROP_BOUNDARY,
      g_param_spec_enum("boundary", "Boundary model",
                        "Kernel boundary: the sub-pixel grey-level edge, or the union of pixel squares",
                        GST_TYPE_RICE_LENGTH_BOUNDARY, (gint)d.boundary,
                        (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING)));
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_LENGTH_DEFINITION, (GstPluginAPIFlags)0);
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_LENGTH_BOUNDARY, (GstPluginAPIFlags)0);
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice kernel length", "Filter/Analyzer/Video",
                                        "Measures length, width, area and perimeter of single kernels in mm "
                                        "(seven length definitions, thesis §2.4)",
                                        "rice-broken project");
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_length_process;
  GST_DEBUG_CATEGORY_INIT(rice_length_debug, "ricelength", 0, "rice kernel length");
}

static void gst_rice_length_finalize(GObject* object) {
  rice_members_destroy(&GST_RICE_LENGTH(object)->settings);
  G_OBJECT_CLASS(gst_rice_length_parent_class)->finalize(object);
}

static void gst_rice_length_init(GstRiceLength* self) { rice_members_construct(&self->settings); }
