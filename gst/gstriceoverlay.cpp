/**
 * SECTION:element-riceoverlay
 * @title: riceoverlay
 *
 * Turns the measured grey stream into colour video showing what the chain
 * saw, as the thesis's Fig. 6.1 does: every object tinted and outlined by its
 * status (a measured single as head or broken, touching kernels, clumps,
 * edge-touching objects, dust), the measured length drawn as a line along
 * each single kernel, and a corner legend with the broken % and 95 %
 * half-width of the batch ricebatch last reported. It draws only: the objects
 * come from the per-frame record (RiceFrameMeta), the figures from the meta
 * ricebatch attaches (RICE_BATCH_FIGURES_META_NAME); the metas stay on the
 * output buffers. Output is BGRx or RGBx, as downstream prefers.
 *
 * Input is GRAY8 or GRAY16_LE. A 16-bit frame is shown by mapping
 * 0..2^gray16-significant-bits - 1 linearly onto 0..255 (12 for a Mono12
 * camera, whose data occupies 0..4095; default 16), for display only: the
 * measurement upstream bins the 16-bit levels its own way
 * (docs/segmentation.md, "16-bit frames").
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=200 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch
 * batch-grains=1000 ! riceoverlay line-width=2 ! videoconvert ! autovideosink
 * ]|
 */
#include "gstriceoverlay.h"

#include <stdexcept>
#include <vector>

#include "common/rice-batch-figures.h"
#include "common/rice-element.h"
#include "common/rice-frame-view.h"
#include "common/rice-settings.h"
#include "draw/overlay.h"
#include "meta/rice-frame-meta-impl.h"

GST_DEBUG_CATEGORY_STATIC(rice_overlay_debug);
#define GST_CAT_DEFAULT rice_overlay_debug

enum {
  PROP_0,
  PROP_LINE_WIDTH,
  PROP_FILL,
  PROP_LEGEND,
  PROP_GRAY16_SIGNIFICANT_BITS,
  PROP_COLOUR_LENGTH_LINE,
  PROP_COLOUR_FIRST,  // then one per rice::OverlayCategory, in its order
};

struct ColourProperty {
  rice::OverlayCategory category;
  const char* name;
  const char* nick;
  const char* blurb;
};

static const ColourProperty kColourProperties[] = {
    {rice::OverlayCategory::head, "colour-head", "Head kernel colour", "0xRRGGBB of measured head kernels"},
    {rice::OverlayCategory::broken, "colour-broken", "Broken kernel colour", "0xRRGGBB of measured broken kernels"},
    {rice::OverlayCategory::single, "colour-single", "Unclassified single colour",
     "0xRRGGBB of single kernels riceclassify has not classified"},
    {rice::OverlayCategory::touching, "colour-touching", "Touching kernels colour",
     "0xRRGGBB of objects holding two or more kernels (thesis Fig. 6.1: red)"},
    {rice::OverlayCategory::clump, "colour-clump", "Clump colour",
     "0xRRGGBB of clumps by area (thesis Fig. 6.1: dark blue)"},
    {rice::OverlayCategory::edge, "colour-edge", "Edge-touching colour",
     "0xRRGGBB of objects cut by the frame border (thesis Fig. 6.1: light blue)"},
    {rice::OverlayCategory::dust, "colour-dust", "Dust colour", "0xRRGGBB of dust specks"},
    {rice::OverlayCategory::unknown, "colour-unknown", "Unknown status colour",
     "0xRRGGBB of objects ricesingles has not judged"},
};

constexpr int kDefaultGray16SignificantBits = 16;

// Copied once per frame.
struct OverlaySettings {
  rice::OverlayStyle style;
  int gray16_significant_bits = kDefaultGray16SignificantBits;
};

// No State: each picture is drawn from its own frame's meta.
struct _GstRiceOverlay {
  GstVideoFilter parent;
  OverlaySettings settings;  // under GST_OBJECT_LOCK
};

G_DEFINE_TYPE(GstRiceOverlay, gst_rice_overlay, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE(riceoverlay, "riceoverlay", GST_RANK_NONE, GST_TYPE_RICE_OVERLAY);

#define RICE_OVERLAY_SINK_CAPS                                                        \
  "video/x-raw, format = (string) { GRAY8, GRAY16_LE }, width = (int) [ 1, 32767 ], " \
  "height = (int) [ 1, 32767 ], framerate = (fraction) [ 0/1, MAX ]"
#define RICE_OVERLAY_SRC_CAPS                                                   \
  "video/x-raw, format = (string) { BGRx, RGBx }, width = (int) [ 1, 32767 ], " \
  "height = (int) [ 1, 32767 ], framerate = (fraction) [ 0/1, MAX ]"

static guint colour_to_uint(rice::OverlayColour c) { return ((guint)c.r << 16) | ((guint)c.g << 8) | c.b; }

static void gst_rice_overlay_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceOverlay* self = GST_RICE_OVERLAY(object);
  GST_OBJECT_LOCK(self);
  if (prop_id >= PROP_COLOUR_FIRST && prop_id < PROP_COLOUR_FIRST + G_N_ELEMENTS(kColourProperties)) {
    const ColourProperty& p = kColourProperties[prop_id - PROP_COLOUR_FIRST];
    self->settings.style.colours[(int)p.category] = rice::overlay_colour_from_rgb(g_value_get_uint(value));
    GST_OBJECT_UNLOCK(self);
    return;
  }
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      self->settings.style.line_width_px = (int)g_value_get_uint(value);
      break;
    case PROP_FILL:
      self->settings.style.fill = g_value_get_boolean(value);
      break;
    case PROP_LEGEND:
      self->settings.style.legend = g_value_get_boolean(value);
      break;
    case PROP_GRAY16_SIGNIFICANT_BITS:
      self->settings.gray16_significant_bits = (int)g_value_get_uint(value);
      break;
    case PROP_COLOUR_LENGTH_LINE:
      self->settings.style.length_line = rice::overlay_colour_from_rgb(g_value_get_uint(value));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_overlay_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceOverlay* self = GST_RICE_OVERLAY(object);
  GST_OBJECT_LOCK(self);
  if (prop_id >= PROP_COLOUR_FIRST && prop_id < PROP_COLOUR_FIRST + G_N_ELEMENTS(kColourProperties)) {
    const ColourProperty& p = kColourProperties[prop_id - PROP_COLOUR_FIRST];
    g_value_set_uint(value, colour_to_uint(self->settings.style.colours[(int)p.category]));
    GST_OBJECT_UNLOCK(self);
    return;
  }
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      g_value_set_uint(value, (guint)self->settings.style.line_width_px);
      break;
    case PROP_FILL:
      g_value_set_boolean(value, self->settings.style.fill);
      break;
    case PROP_LEGEND:
      g_value_set_boolean(value, self->settings.style.legend);
      break;
    case PROP_GRAY16_SIGNIFICANT_BITS:
      g_value_set_uint(value, (guint)self->settings.gray16_significant_bits);
      break;
    case PROP_COLOUR_LENGTH_LINE:
      g_value_set_uint(value, colour_to_uint(self->settings.style.length_line));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

// Same size and rate on both sides; grey formats in, colour formats out.
static GstCaps* gst_rice_overlay_transform_caps(GstBaseTransform* /*trans*/, GstPadDirection direction, GstCaps* caps,
                                                GstCaps* filter) {
  GstCaps* result = gst_caps_new_empty();
  const char* formats[2] = {"BGRx", "RGBx"};
  if (direction == GST_PAD_SRC) {
    formats[0] = "GRAY8";
    formats[1] = "GRAY16_LE";
  }
  for (guint i = 0; i < gst_caps_get_size(caps); ++i) {
    GstStructure* s = gst_structure_copy(gst_caps_get_structure(caps, i));
    gst_structure_remove_fields(s, "format", "colorimetry", "chroma-site", nullptr);
    GValue list = G_VALUE_INIT, item = G_VALUE_INIT;
    g_value_init(&list, GST_TYPE_LIST);
    g_value_init(&item, G_TYPE_STRING);
    for (const char* f : formats) {
      g_value_set_string(&item, f);
      gst_value_list_append_value(&list, &item);
    }
    gst_structure_take_value(s, "format", &list);
    g_value_unset(&item);
    result = gst_caps_merge_structure(result, s);
  }
  if (filter) {
    GstCaps* filtered = gst_caps_intersect_full(filter, result, GST_CAPS_INTERSECT_FIRST);
    gst_caps_unref(result);
    result = filtered;
  }
  return result;
}

// The picture has the frame's geometry: metas that depend only on it (the
// per-frame record, the region-of-interest metas) stay valid across the change
// of format, and go downstream with the picture.
static gboolean gst_rice_overlay_transform_meta(GstBaseTransform* trans, GstBuffer* outbuf, GstMeta* meta,
                                                GstBuffer* inbuf) {
  static const gchar* geometry_tags[] = {GST_META_TAG_VIDEO_STR, GST_META_TAG_VIDEO_SIZE_STR,
                                         GST_META_TAG_VIDEO_ORIENTATION_STR, nullptr};
  const gchar* const* tags = gst_meta_api_type_get_tags(meta->info->api);
  gboolean geometry_only = tags != nullptr;
  for (guint i = 0; tags && tags[i]; ++i) geometry_only &= g_strv_contains(geometry_tags, tags[i]);
  if (geometry_only) return TRUE;
  return GST_BASE_TRANSFORM_CLASS(gst_rice_overlay_parent_class)->transform_meta(trans, outbuf, meta, inbuf);
}

static GstFlowReturn gst_rice_overlay_transform_frame(GstVideoFilter* filter, GstVideoFrame* in, GstVideoFrame* out) {
  GstRiceOverlay* self = GST_RICE_OVERLAY(filter);
  const OverlaySettings settings = rice_settings_copy(self, self->settings);
  const rice::OverlayStyle& style = settings.style;
  const int significant_bits = settings.gray16_significant_bits;

  RiceFrameMeta* meta = (RiceFrameMeta*)gst_buffer_get_meta(in->buffer, rice_frame_meta_api_get_type());
  if (!meta || !meta->frame) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT,
                      ("riceoverlay draws the objects found by ricesegment: put ricesegment (and the rest of the "
                       "chain) upstream of it"),
                      ("buffer %" GST_PTR_FORMAT " carries no RiceFrameMeta", in->buffer));
    return GST_FLOW_ERROR;
  }
  const RiceFrame* frame = meta->frame;
  std::vector<rice::OverlayObject> objects;
  objects.reserve(frame->n_objects);
  for (guint i = 0; i < frame->n_objects; ++i) {
    const RiceObject* o = &frame->objects[i];
    rice::OverlayObject d;
    d.category = rice::overlay_category(rice_object_status(o), rice_object_class(o));
    d.contour = rice_frame_object_contour(frame, o);
    d.has_length_line = (frame->stages & RICE_STAGE_LENGTH) && o->status == RICE_OBJECT_STATUS_SINGLE;
    d.length_from = {o->length_x0, o->length_y0};
    d.length_to = {o->length_x1, o->length_y1};
    objects.push_back(d);
  }
  rice::OverlayLegend legend;
  RiceBatchFigures f;
  if (rice_batch_figures_get(in->buffer, &f)) {
    legend.has_batch = f.has_batch;
    legend.partial = f.partial;
    legend.batch = f.batch;
    legend.kernels = f.kernels;
    legend.kernels_in_progress = f.kernels_in_progress;
    legend.broken_pct = f.broken_pct;
    legend.ci95_half_width = f.broken_pct_ci95;
    legend.warnings = f.warnings;
  }

  const cv::Mat grey = rice_frame_grey_view(in);
  cv::Mat picture(GST_VIDEO_FRAME_HEIGHT(out), GST_VIDEO_FRAME_WIDTH(out), CV_8UC4, GST_VIDEO_FRAME_PLANE_DATA(out, 0),
                  GST_VIDEO_FRAME_PLANE_STRIDE(out, 0));
  const rice::OverlayChannelOrder order = GST_VIDEO_FRAME_FORMAT(out) == GST_VIDEO_FORMAT_RGBx
                                              ? rice::OverlayChannelOrder::rgbx
                                              : rice::OverlayChannelOrder::bgrx;
  try {
    rice::render_grey_background(grey, picture, order, significant_bits);
    rice::draw_overlay(picture, order, objects, legend, style);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, FAILED, ("riceoverlay could not draw the frame: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  GST_LOG_OBJECT(self, "drew %u objects", frame->n_objects);
  return GST_FLOW_OK;
}

static void gst_rice_overlay_finalize(GObject* object);

static void gst_rice_overlay_class_init(GstRiceOverlayClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass* element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  GstVideoFilterClass* filter_class = GST_VIDEO_FILTER_CLASS(klass);
  gobject_class->set_property = gst_rice_overlay_set_property;
  gobject_class->get_property = gst_rice_overlay_get_property;
  gobject_class->finalize = gst_rice_overlay_finalize;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  const rice::OverlayStyle d;
  g_object_class_install_property(
      gobject_class, PROP_LINE_WIDTH,
      g_param_spec_uint("line-width", "Line width (px)", "Width of the outlines and the length lines, in pixels", 1, 32,
                        (guint)d.line_width_px, flags));
  g_object_class_install_property(
      gobject_class, PROP_FILL,
      g_param_spec_boolean("fill", "Tint objects", "Tint every object's pixels with its colour, not only its outline",
                           d.fill, flags));
  g_object_class_install_property(
      gobject_class, PROP_LEGEND,
      g_param_spec_boolean("legend", "Legend",
                           "Draw the legend: the last batch's broken % and 95 % interval, the batch in progress, the colour key",
                           d.legend, flags));
  g_object_class_install_property(
      gobject_class, PROP_GRAY16_SIGNIFICANT_BITS,
      g_param_spec_uint("gray16-significant-bits", "Significant bits of GRAY16 input",
                        "For GRAY16_LE input: the bits the camera fills (12 for Mono12 in a 16-bit container), "
                        "mapped onto the picture's 0..255",
                        9, 16, kDefaultGray16SignificantBits, flags));
  g_object_class_install_property(
      gobject_class, PROP_COLOUR_LENGTH_LINE,
      g_param_spec_uint("colour-length-line", "Length line colour",
                        "Colour of the length line on single kernels, 0xRRGGBB",
                        0, 0xFFFFFF, colour_to_uint(d.length_line), flags));
  for (guint i = 0; i < G_N_ELEMENTS(kColourProperties); ++i) {
    const ColourProperty& p = kColourProperties[i];
    const guint colour = colour_to_uint(d.colours[(int)p.category]);
    gchar* blurb = g_strdup_printf("%s; default 0x%06X", p.blurb, colour);  // gst-inspect shows defaults in decimal
    g_object_class_install_property(
        gobject_class, PROP_COLOUR_FIRST + i,
        g_param_spec_uint(p.name, p.nick, g_intern_string(blurb), 0, 0xFFFFFF, colour, flags));
    g_free(blurb);
  }
  GstCaps* sink_caps = gst_caps_from_string(RICE_OVERLAY_SINK_CAPS);
  GstCaps* src_caps = gst_caps_from_string(RICE_OVERLAY_SRC_CAPS);
  gst_element_class_add_pad_template(element_class,
                                     gst_pad_template_new("sink", GST_PAD_SINK, GST_PAD_ALWAYS, sink_caps));
  gst_element_class_add_pad_template(element_class, gst_pad_template_new("src", GST_PAD_SRC, GST_PAD_ALWAYS, src_caps));
  gst_caps_unref(sink_caps);
  gst_caps_unref(src_caps);
  gst_element_class_set_static_metadata(element_class, "Rice overlay", "Filter/Effect/Video",
                                        "Draws what the chain saw: objects coloured by status and class, measured "
                                        "lengths, and the batch figure (thesis Fig. 6.1)",
                                        "rice-broken project");
  trans_class->transform_caps = gst_rice_overlay_transform_caps;
  trans_class->passthrough_on_same_caps = FALSE;
  trans_class->transform_meta = gst_rice_overlay_transform_meta;
  filter_class->transform_frame = gst_rice_overlay_transform_frame;
  GST_DEBUG_CATEGORY_INIT(rice_overlay_debug, "riceoverlay", 0, "rice overlay");
}

static void gst_rice_overlay_finalize(GObject* object) {
  rice_members_destroy(&GST_RICE_OVERLAY(object)->settings);
  G_OBJECT_CLASS(gst_rice_overlay_parent_class)->finalize(object);
}

static void gst_rice_overlay_init(GstRiceOverlay* self) { rice_members_construct(&self->settings); }
