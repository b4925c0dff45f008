/**
 * SECTION:element-ricesegment
 * @title: ricesegment
 *
 * Finds the objects of a monochrome frame of rice on a dark background: one
 * of the nine contour-extraction methods of thesis §2.3 / §3.3 (`method`,
 * default SMOOTHHYBRIDHIST, §3.3.1: Otsu per tile, the empty-tile peak
 * detector, a Gaussian over the tile thresholds, interpolated per pixel; chosen
 * by Experiments 3.6 and 3.7, see docs/segmentation.md) and the post filters of
 * §3.3.2 (holes filled, 8-connected objects, dust, clumps and edge-touching
 * objects flagged). Every method keeps the empty-frame guarantee: a frame whose
 * tiles show no two-peak histogram (§3.3.1) whose upper class stands clear of the
 * background noise yields no object. The objects and their contours
 * travel with the buffer in a RiceFrameMeta for the next stages. The pixels
 * pass through untouched.
 *
 * GRAY8 and GRAY16_LE (Mono10/12/16 cameras through aravissrc) are accepted.
 * A 16-bit frame is binned over its own occupied range, [min, max], into 256
 * bins of 2^shift counts (lib/segment/grey_binning.h): the thresholds are found
 * on the full 16-bit range (a Mono12 frame's 0..4095 gets bins of 16 counts,
 * content within 256 counts a bin per count), and the parameters in grey levels
 * are in those bins (docs/segmentation.md, "16-bit frames").
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * gst-launch-1.0 ricesimsrc num-buffers=10 ! ricesegment method=canny canny-sigma=1.5 ! fakesink
 * gst-launch-1.0 aravissrc camera-name=192.168.1.20 ! video/x-raw,format=GRAY16_LE ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=report.jsonl ! fakesink
 * ]|
 */
#include "gstricesegment.h"

#include <memory>

#include <opencv2/core.hpp>

#include "common/rice-element.h"
#include "common/rice-enum.h"
#include "common/rice-frame-view.h"
#include "common/rice-settings.h"
#include "common/rice-stage.h"
#include "meta/rice-frame-meta-impl.h"
#include "segment/grey_binning.h"
#include "segment/post_filters.h"
#include "segment/segmenter.h"

GST_DEBUG_CATEGORY_STATIC(rice_segment_debug);
#define GST_CAT_DEFAULT rice_segment_debug

enum { PROP_0, PROP_TILES_X, PROP_TILES_Y, PROP_PEAK_ETA, PROP_SMOOTH_KERNEL, PROP_SMOOTH_SIGMA, PROP_DUST_AREA_MM2,
       PROP_CLUMP_AREA_MM2, PROP_METHOD, PROP_WINDOW, PROP_NIBLACK_K, PROP_SAUVOLA_K, PROP_SAUVOLA_RANGE, PROP_LOG_SIGMA,
       PROP_LOG_THRESHOLD, PROP_CANNY_SIGMA, PROP_CANNY_LOW, PROP_CANNY_HIGH };

#define GST_TYPE_RICE_SEGMENT_METHOD (gst_rice_segment_method_get_type())

// The GEnum of the method property; values are rice::SegmentMethod's.
static GType gst_rice_segment_method_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    g_once_init_leave(&type, rice_enum_register("GstRiceSegmentMethod", rice::all_segment_methods(),
                                                rice::to_string, rice::thesis_name, rice::summary));
  }
  return type;
}

// Read once per frame.
struct SegmentSettings {
  rice::SegmentParams segment_params;
  rice::PostFilterAreasMm2 filter_areas;
};

struct SegmentState {
  guint64 frame_index = 0;
  rice::BorderedBinary binary;  // reused between frames; traced where it lies
};

struct _GstRiceSegment {
  GstRiceStage parent;
  SegmentSettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<SegmentState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceSegment, gst_rice_segment, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricesegment, "ricesegment", GST_RANK_NONE, GST_TYPE_RICE_SEGMENT);

static void gst_rice_segment_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  GST_OBJECT_LOCK(self);
  SegmentSettings& s = self->settings;
  switch (prop_id) {
    case PROP_TILES_X: s.segment_params.tiles.tiles_x = g_value_get_int(value); break;
    case PROP_TILES_Y: s.segment_params.tiles.tiles_y = g_value_get_int(value); break;
    case PROP_PEAK_ETA: s.segment_params.tiles.peak_eta = g_value_get_double(value) / 100.0; break;
    case PROP_SMOOTH_KERNEL: {
      const int k = g_value_get_int(value);
      if (k % 2 == 0) {
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "smooth-kernel", "%d is even; the Gaussian needs an odd size (kept %d)", k,
                          s.segment_params.tiles.smooth_kernel);
        return;
      }
      s.segment_params.tiles.smooth_kernel = k;
      break;
    }
    case PROP_SMOOTH_SIGMA: s.segment_params.tiles.smooth_sigma = g_value_get_double(value); break;
    case PROP_METHOD: s.segment_params.method = (rice::SegmentMethod)g_value_get_enum(value); break;
    case PROP_WINDOW: {
      const int w = g_value_get_int(value);
      if (w % 2 == 0) {
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "window", "%d is even; the window needs a centre pixel (kept %d)", w,
                          s.segment_params.local.window_px);
        return;
      }
      s.segment_params.local.window_px = w;
      break;
    }
    case PROP_NIBLACK_K: s.segment_params.local.niblack_k = g_value_get_double(value); break;
    case PROP_SAUVOLA_K: s.segment_params.local.sauvola_k = g_value_get_double(value); break;
    case PROP_SAUVOLA_RANGE: s.segment_params.local.sauvola_range = g_value_get_double(value); break;
    case PROP_LOG_SIGMA: s.segment_params.edge.log_sigma = g_value_get_double(value); break;
    case PROP_LOG_THRESHOLD: s.segment_params.edge.log_threshold = g_value_get_double(value); break;
    case PROP_CANNY_SIGMA: s.segment_params.edge.canny_sigma = g_value_get_double(value); break;
    case PROP_CANNY_LOW:
    case PROP_CANNY_HIGH: {
      const double v = g_value_get_double(value);
      const double low = prop_id == PROP_CANNY_LOW ? v : s.segment_params.edge.canny_low;
      const double high = prop_id == PROP_CANNY_HIGH ? v : s.segment_params.edge.canny_high;
      if (low > high) {
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, prop_id == PROP_CANNY_LOW ? "canny-low" : "canny-high",
                          "canny-low (%g) must not exceed canny-high (%g); kept the old value", low, high);
        return;
      }
      s.segment_params.edge.canny_low = low;
      s.segment_params.edge.canny_high = high;
      break;
    }
    case PROP_DUST_AREA_MM2: s.filter_areas.dust_area_mm2 = g_value_get_double(value); break;
    case PROP_CLUMP_AREA_MM2: s.filter_areas.clump_area_mm2 = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_segment_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  GST_OBJECT_LOCK(self);
  const SegmentSettings& s = self->settings;
  switch (prop_id) {
    case PROP_TILES_X: g_value_set_int(value, s.segment_params.tiles.tiles_x); break;
    case PROP_TILES_Y: g_value_set_int(value, s.segment_params.tiles.tiles_y); break;
    case PROP_PEAK_ETA: g_value_set_double(value, s.segment_params.tiles.peak_eta * 100.0); break;
    case PROP_SMOOTH_KERNEL: g_value_set_int(value, s.segment_params.tiles.smooth_kernel); break;
    case PROP_SMOOTH_SIGMA: g_value_set_double(value, s.segment_params.tiles.smooth_sigma); break;
    case PROP_METHOD: g_value_set_enum(value, (gint)s.segment_params.method); break;
    case PROP_WINDOW: g_value_set_int(value, s.segment_params.local.window_px); break;
    case PROP_NIBLACK_K: g_value_set_double(value, s.segment_params.local.niblack_k); break;
    case PROP_SAUVOLA_K: g_value_set_double(value, s.segment_params.local.sauvola_k); break;
    case PROP_SAUVOLA_RANGE: g_value_set_double(value, s.segment_params.local.sauvola_range); break;
    case PROP_LOG_SIGMA: g_value_set_double(value, s.segment_params.edge.log_sigma); break;
    case PROP_LOG_THRESHOLD: g_value_set_double(value, s.segment_params.edge.log_threshold); break;
    case PROP_CANNY_SIGMA: g_value_set_double(value, s.segment_params.edge.canny_sigma); break;
    case PROP_CANNY_LOW: g_value_set_double(value, s.segment_params.edge.canny_low); break;
    case PROP_CANNY_HIGH: g_value_set_double(value, s.segment_params.edge.canny_high); break;
    case PROP_DUST_AREA_MM2: g_value_set_double(value, s.filter_areas.dust_area_mm2); break;
    case PROP_CLUMP_AREA_MM2: g_value_set_double(value, s.filter_areas.clump_area_mm2); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static gboolean gst_rice_segment_start(GstBaseTransform* trans) {
  GST_RICE_SEGMENT(trans)->state = std::make_unique<SegmentState>();
  return TRUE;
}

static gboolean gst_rice_segment_stop(GstBaseTransform* trans) {
  GST_RICE_SEGMENT(trans)->state.reset();
  return TRUE;
}

// In place and read-only: the frame is mapped for reading and only the meta changes.
static GstFlowReturn gst_rice_segment_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceSegment* self = GST_RICE_SEGMENT(stage);
  GstVideoFilter* filter = GST_VIDEO_FILTER(stage);
  const SegmentSettings settings = rice_settings_copy(self, self->settings);
  const rice::SegmentParams& segment_params = settings.segment_params;
  const rice::PostFilterAreasMm2& filter_areas = settings.filter_areas;
  SegmentState& st = *self->state;
  const rice::Calibration& calibration = gst_rice_stage_frame_calibration(stage, buffer);

  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &filter->in_info, buffer, GST_MAP_READ)) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map the frame for reading"), (nullptr));
    return GST_FLOW_ERROR;
  }
  const int width = GST_VIDEO_FRAME_WIDTH(&frame), height = GST_VIDEO_FRAME_HEIGHT(&frame);
  const cv::Mat gray = rice_frame_grey_view(&frame);
  const bool sixteen_bit = gray.depth() == CV_16U;
  if (sixteen_bit && gst_debug_category_get_threshold(GST_CAT_DEFAULT) >= GST_LEVEL_LOG) {
    const rice::GreyBinning binning = rice::occupied_range_binning(gray);
    GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": 16-bit levels from %d in bins of %d counts", st.frame_index,
                   binning.offset, 1 << binning.shift);
  }
  std::vector<rice::SegmentedObject> objects;
  try {
    // The area limits in pixels at the frame centre's scale.
    const rice::PostFilterParams filter_params = rice::post_filter_params_in_px(
        filter_areas, calibration.pixel_area_mm2(cv::Point2d((width - 1) / 2.0, (height - 1) / 2.0)));
    rice::segment_frame(gray, segment_params, st.binary.frame(gray.size()));
    objects = rice::extract_objects(st.binary, filter_params);
  } catch (const std::exception& e) {
    gst_video_frame_unmap(&frame);
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Segmentation failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  gst_video_frame_unmap(&frame);

  GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %zu objects (%s)", st.frame_index, objects.size(),
                 rice::thesis_name(segment_params.method));
  rice_buffer_set_frame(buffer, rice_frame_new(st.frame_index, width, height, objects));
  st.frame_index++;
  return GST_FLOW_OK;
}

static void gst_rice_segment_finalize(GObject* object);

static void gst_rice_segment_class_init(GstRiceSegmentClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass* element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);

  gobject_class->set_property = gst_rice_segment_set_property;
  gobject_class->get_property = gst_rice_segment_get_property;
  gobject_class->finalize = gst_rice_segment_finalize;
  const rice::SegmentParams defaults;
  const rice::SmoothHybridHistParams& t = defaults.tiles;
  const rice::LocalThresholdParams& l = defaults.local;
  const rice::EdgeParams& e = defaults.edge;
  const rice::PostFilterAreasMm2 f;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_TILES_X,
      g_param_spec_int("tiles-x", "Tiles across", "Number of tile columns of the threshold grid (thesis §3.3.3: 8)",
                       1, 256, t.tiles_x, flags));
  g_object_class_install_property(
      gobject_class, PROP_TILES_Y,
      g_param_spec_int("tiles-y", "Tiles down", "Number of tile rows of the threshold grid (thesis §3.3.3: 8)", 1,
                       256, t.tiles_y, flags));
  g_object_class_install_property(
      gobject_class, PROP_PEAK_ETA,
      g_param_spec_double("peak-eta", "Peak threshold (%)",
                          "Minimum histogram peak, in % of a tile's pixels; a tile without two peaks is empty",
                          0.0, 100.0, t.peak_eta * 100.0, flags));
  g_object_class_install_property(
      gobject_class, PROP_SMOOTH_KERNEL,
      g_param_spec_int("smooth-kernel", "Smoothing kernel (tiles)",
                       "Size of the Gaussian over the tile thresholds, odd, in tiles (thesis §3.3.3: 7)", 1, 255,
                       t.smooth_kernel, flags));
  g_object_class_install_property(
      gobject_class, PROP_SMOOTH_SIGMA,
      g_param_spec_double("smooth-sigma", "Smoothing sigma (tiles)",
                          "Gaussian over smoothhybridhist's tile thresholds, in tiles",
                          0.01, 1000.0, t.smooth_sigma, flags));
  g_object_class_install_property(
      gobject_class, PROP_DUST_AREA_MM2,
      g_param_spec_double("dust-area-mm2", "Dust area (mm²)",
                          "Smaller objects are dust, in mm² at the frame's scale",
                          0.0, 1e6, f.dust_area_mm2, flags));
  g_object_class_install_property(
      gobject_class, PROP_CLUMP_AREA_MM2,
      g_param_spec_double("clump-area-mm2", "Clump area (mm²)",
                          "Larger objects are clumps, in mm² at the frame's scale",
                          0.0, 1e6, f.clump_area_mm2, flags));

  g_object_class_install_property(
      gobject_class, PROP_METHOD,
      g_param_spec_enum("method", "Segmentation method",
                        "Contour-extraction method (thesis §2.3, §3.3)",
                        GST_TYPE_RICE_SEGMENT_METHOD, (gint)defaults.method, flags));
  g_object_class_install_property(
      gobject_class, PROP_WINDOW,
      g_param_spec_int("window", "Local window (px)",
                       "Window side of localvar and localvarratio, odd, in px",
                       1, 4095, l.window_px, flags));
  g_object_class_install_property(
      gobject_class, PROP_NIBLACK_K,
      g_param_spec_double("niblack-k", "Niblack k",
                          "k of localvar, t = mu + k sigma on the negative image (thesis eq. 2.17: usually -0.2)",
                          -10.0, 10.0, l.niblack_k, flags));
  g_object_class_install_property(
      gobject_class, PROP_SAUVOLA_K,
      g_param_spec_double("sauvola-k", "Sauvola k",
                          "k of localvarratio (Sauvola's threshold)",
                          -10.0, 10.0, l.sauvola_k, flags));
  g_object_class_install_property(
      gobject_class, PROP_SAUVOLA_RANGE,
      g_param_spec_double("sauvola-range", "Sauvola R (grey levels)",
                          "Dynamic range R of the standard deviation for localvarratio, in grey levels",
                          0.001, 1e6, l.sauvola_range, flags));
  g_object_class_install_property(
      gobject_class, PROP_LOG_SIGMA,
      g_param_spec_double("log-sigma", "LoG sigma (px)",
                          "Gaussian of the log method, in px",
                          0.01, 100.0, e.log_sigma, flags));
  g_object_class_install_property(
      gobject_class, PROP_LOG_THRESHOLD,
      g_param_spec_double("log-threshold", "LoG threshold (grey levels/px^2)",
                          "log foreground: Laplacian of Gaussian below minus this, in grey levels per px²",
                          0.0, 1e6, e.log_threshold, flags));
  g_object_class_install_property(
      gobject_class, PROP_CANNY_SIGMA,
      g_param_spec_double("canny-sigma", "Canny sigma (px)",
                          "Gaussian before canny, in px (0: none)",
                          0.0, 100.0, e.canny_sigma, flags));
  g_object_class_install_property(
      gobject_class, PROP_CANNY_LOW,
      g_param_spec_double("canny-low", "Canny low threshold",
                          "Lower hysteresis threshold of canny on the Sobel gradient magnitude (at most canny-high)",
                          0.0, 1e6, e.canny_low, flags));
  g_object_class_install_property(
      gobject_class, PROP_CANNY_HIGH,
      g_param_spec_double("canny-high", "Canny high threshold",
                          "Upper hysteresis threshold of canny on the Sobel gradient magnitude (at least canny-low)",
                          0.0, 1e6, e.canny_high, flags));

  gst_element_class_set_static_metadata(element_class, "Rice segmentation", "Filter/Analyzer/Video",
                                        "Finds rice kernels on a dark background (nine contour-extraction "
                                        "methods, default SMOOTHHYBRIDHIST, and the post filters of thesis §3.3)",
                                        "rice-broken project");
  trans_class->start = gst_rice_segment_start;
  trans_class->stop = gst_rice_segment_stop;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_segment_process;
  GST_DEBUG_CATEGORY_INIT(rice_segment_debug, "ricesegment", 0, "rice segmentation");
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_SEGMENT_METHOD, (GstPluginAPIFlags)0);
}

static void gst_rice_segment_init(GstRiceSegment* self) { rice_members_construct(&self->settings, &self->state); }

static void gst_rice_segment_finalize(GObject* object) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_segment_parent_class)->finalize(object);
}
