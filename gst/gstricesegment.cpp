/**
 * SECTION:element-ricesegment
 * @title: ricesegment
 *
 * Finds the objects of a monochrome frame of rice on a dark background:
 * SMOOTHHYBRIDHIST thresholding (thesis §3.3.1: Otsu per tile, the empty-tile
 * peak detector, a Gaussian over the tile thresholds, interpolated per pixel)
 * and the post filters of §3.3.2 (holes filled, 8-connected objects, dust,
 * clumps and edge-touching objects flagged). The objects and their contours
 * travel with the buffer in a RiceFrameMeta for the next stages. The pixels
 * pass through untouched.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstricesegment.h"

#include <opencv2/core.hpp>

#include "common/rice-element.h"
#include "common/rice-stage.h"
#include "meta/rice-frame-meta-impl.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"

GST_DEBUG_CATEGORY_STATIC(rice_segment_debug);
#define GST_CAT_DEFAULT rice_segment_debug

enum { PROP_0, PROP_TILES_X, PROP_TILES_Y, PROP_PEAK_ETA, PROP_SMOOTH_KERNEL, PROP_SMOOTH_SIGMA, PROP_DUST_AREA,
       PROP_CLUMP_AREA };

struct _GstRiceSegment {
  GstRiceStage parent;
  // Settings, under GST_OBJECT_LOCK.
  rice::SmoothHybridHistParams threshold_params;
  rice::PostFilterParams filter_params;
  // Streaming state.
  guint64 frame_index;
  cv::Mat binary;  // reused between frames
};

G_DEFINE_TYPE(GstRiceSegment, gst_rice_segment, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricesegment, "ricesegment", GST_RANK_NONE, GST_TYPE_RICE_SEGMENT);

static void gst_rice_segment_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_TILES_X: self->threshold_params.tiles_x = g_value_get_int(value); break;
    case PROP_TILES_Y: self->threshold_params.tiles_y = g_value_get_int(value); break;
    case PROP_PEAK_ETA: self->threshold_params.peak_eta = g_value_get_double(value) / 100.0; break;
    case PROP_SMOOTH_KERNEL: {
      const int k = g_value_get_int(value);
      if (k % 2 == 0) {
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "smooth-kernel", "%d is even; the Gaussian needs an odd size (kept %d)", k,
                          self->threshold_params.smooth_kernel);
        return;
      }
      self->threshold_params.smooth_kernel = k;
      break;
    }
    case PROP_SMOOTH_SIGMA: self->threshold_params.smooth_sigma = g_value_get_double(value); break;
    case PROP_DUST_AREA: self->filter_params.dust_area_px = g_value_get_double(value); break;
    case PROP_CLUMP_AREA: self->filter_params.clump_area_px = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_segment_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  GST_OBJECT_LOCK(self);
  switch (prop_id) {
    case PROP_TILES_X: g_value_set_int(value, self->threshold_params.tiles_x); break;
    case PROP_TILES_Y: g_value_set_int(value, self->threshold_params.tiles_y); break;
    case PROP_PEAK_ETA: g_value_set_double(value, self->threshold_params.peak_eta * 100.0); break;
    case PROP_SMOOTH_KERNEL: g_value_set_int(value, self->threshold_params.smooth_kernel); break;
    case PROP_SMOOTH_SIGMA: g_value_set_double(value, self->threshold_params.smooth_sigma); break;
    case PROP_DUST_AREA: g_value_set_double(value, self->filter_params.dust_area_px); break;
    case PROP_CLUMP_AREA: g_value_set_double(value, self->filter_params.clump_area_px); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static gboolean gst_rice_segment_start(GstBaseTransform* trans) {
  GST_RICE_SEGMENT(trans)->frame_index = 0;
  return TRUE;
}

// In place and read-only: the frame is mapped for reading and only the meta changes.
static GstFlowReturn gst_rice_segment_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceSegment* self = GST_RICE_SEGMENT(stage);
  GstVideoFilter* filter = GST_VIDEO_FILTER(stage);
  GST_OBJECT_LOCK(self);
  const rice::SmoothHybridHistParams threshold_params = self->threshold_params;
  const rice::PostFilterParams filter_params = self->filter_params;
  GST_OBJECT_UNLOCK(self);

  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &filter->in_info, buffer, GST_MAP_READ)) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map the frame for reading"), (nullptr));
    return GST_FLOW_ERROR;
  }
  const int width = GST_VIDEO_FRAME_WIDTH(&frame), height = GST_VIDEO_FRAME_HEIGHT(&frame);
  // A view of the plane with its own stride: no copy.
  const cv::Mat gray(height, width, CV_8UC1, GST_VIDEO_FRAME_PLANE_DATA(&frame, 0),
                     (size_t)GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0));
  std::vector<rice::SegmentedObject> objects;
  try {
    rice::segment_smooth_hybrid_hist(gray, threshold_params, self->binary);
    objects = rice::extract_objects(self->binary, filter_params);
  } catch (const std::exception& e) {
    gst_video_frame_unmap(&frame);
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Segmentation failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  gst_video_frame_unmap(&frame);

  GST_LOG_OBJECT(self, "frame %" G_GUINT64_FORMAT ": %zu objects", self->frame_index, objects.size());
  rice_buffer_set_frame(buffer, rice_frame_new(self->frame_index, width, height, objects));
  self->frame_index++;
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
  const rice::SmoothHybridHistParams t;
  const rice::PostFilterParams f;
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
                          "Minimum height of a histogram peak, in percent of a tile's pixels; a tile without two "
                          "peaks is empty and borrows its neighbours' threshold (thesis §3.3.1: 0.2 %)",
                          0.0, 100.0, t.peak_eta * 100.0, flags));
  g_object_class_install_property(
      gobject_class, PROP_SMOOTH_KERNEL,
      g_param_spec_int("smooth-kernel", "Smoothing kernel (tiles)",
                       "Size of the Gaussian over the tile thresholds, odd, in tiles (thesis §3.3.3: 7)", 1, 255,
                       t.smooth_kernel, flags));
  g_object_class_install_property(
      gobject_class, PROP_SMOOTH_SIGMA,
      g_param_spec_double("smooth-sigma", "Smoothing sigma (tiles)",
                          "Standard deviation of the Gaussian over the tile thresholds, in tiles (thesis §3.3.3: 2)",
                          0.01, 1000.0, t.smooth_sigma, flags));
  g_object_class_install_property(
      gobject_class, PROP_DUST_AREA,
      g_param_spec_double("dust-area", "Dust area (px)",
                          "Objects with fewer pixels are dust (thesis §3.3.2: 100 px at 12 px/mm, a tenth of a kernel)",
                          0.0, 1e9, f.dust_area_px, flags));
  g_object_class_install_property(
      gobject_class, PROP_CLUMP_AREA,
      g_param_spec_double("clump-area", "Clump area (px)",
                          "Objects with more pixels are clumps (thesis §3.3.2: 2500 px at 12 px/mm, over two kernels)",
                          0.0, 1e9, f.clump_area_px, flags));

  gst_element_class_set_static_metadata(element_class, "Rice segmentation", "Filter/Analyzer/Video",
                                        "Finds rice kernels on a dark background (SMOOTHHYBRIDHIST and the "
                                        "post filters of thesis §3.3)",
                                        "rice-broken project");
  trans_class->start = gst_rice_segment_start;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_segment_process;
  GST_DEBUG_CATEGORY_INIT(rice_segment_debug, "ricesegment", 0, "rice segmentation");
}

static void gst_rice_segment_init(GstRiceSegment* self) {
  new (&self->threshold_params) rice::SmoothHybridHistParams();
  new (&self->filter_params) rice::PostFilterParams();
  new (&self->binary) cv::Mat();
  self->frame_index = 0;
}

static void gst_rice_segment_finalize(GObject* object) {
  GstRiceSegment* self = GST_RICE_SEGMENT(object);
  self->binary.~Mat();
  G_OBJECT_CLASS(gst_rice_segment_parent_class)->finalize(object);
}
