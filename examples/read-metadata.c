/* An appliance reading what the rice elements measured, in C, with only the
 * installed header <gst/rice/rice-frame-meta.h>: the chain is built with
 * gst_parse_launch, a pad probe reads each buffer's per-frame record and its
 * region-of-interest metas, and the bus delivers the "rice-batch" messages.
 *
 *   cc read-metadata.c $(pkg-config --cflags --libs gstreamer-rice-1.0 gstreamer-video-1.0) -o read-metadata
 *   ./read-metadata [PIPELINE-SOURCE]     (default: the simulated chute, 60 frames)
 *
 * Exits non-zero when what the probe saw disagrees with the batch messages.
 */
/* First, so that the build proves the installed header needs nothing before it. */
#include <gst/rice/rice-frame-meta.h>

#include <gst/gst.h>
#include <gst/video/video.h>

typedef struct {
  guint frames;          /* buffers seen by the probe */
  guint frames_with_record;
  guint64 singles;       /* measured single kernels (status single, length measured) */
  guint64 broken;
  guint64 roi_metas;     /* "rice-grain" region-of-interest metas */
} Seen;

static GstPadProbeReturn on_buffer (GstPad * pad, GstPadProbeInfo * info, gpointer user_data)
{
  Seen *seen = user_data;
  GstBuffer *buffer = GST_PAD_PROBE_INFO_BUFFER (info);
  RiceFrameMeta *m = gst_buffer_get_rice_frame_meta (buffer);
  gpointer state = NULL;
  GstMeta *meta;
  (void) pad;
  seen->frames++;
  if (m && m->frame->version == RICE_FRAME_VERSION) {
    const RiceFrame *f = m->frame;
    guint i;
    seen->frames_with_record++;
    for (i = 0; i < f->n_objects; i++) {
      const RiceObject *o = &f->objects[i];
      if (o->status != RICE_OBJECT_STATUS_SINGLE || o->length_mm != o->length_mm /* NaN */ )
        continue;
      seen->singles++;
      if (o->grain_class == RICE_GRAIN_CLASS_BROKEN)
        seen->broken++;
    }
  }
  while ((meta = gst_buffer_iterate_meta_filtered (buffer, &state, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE))) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) meta;
    if (roi->roi_type == g_quark_from_static_string ("rice-grain"))
      seen->roi_metas++;
  }
  return GST_PAD_PROBE_OK;
}

int main (int argc, char **argv)
{
  const gchar *source = argc > 1 ? argv[1] : "ricesimsrc num-buffers=60 coverage=0.03";
  gchar *description;
  GError *error = NULL;
  GstElement *pipeline, *sink;
  GstPad *pad;
  GstBus *bus;
  Seen seen = { 0 };
  guint batches = 0;
  guint64 batch_singles = 0, batch_broken = 0;
  gboolean failed = FALSE;

  gst_init (&argc, &argv);
  description = g_strdup_printf ("%s ! ricesegment ! ricesingles ! ricelength ! riceclassify "
      "! ricebatch batch-grains=300 ! fakesink name=sink", source);
  pipeline = gst_parse_launch (description, &error);
  g_free (description);
  if (!pipeline || error) {
    g_printerr ("could not build the pipeline: %s\n", error ? error->message : "?");
    return 1;
  }
  sink = gst_bin_get_by_name (GST_BIN (pipeline), "sink");
  pad = gst_element_get_static_pad (sink, "sink");
  gst_pad_add_probe (pad, GST_PAD_PROBE_TYPE_BUFFER, on_buffer, &seen, NULL);
  gst_object_unref (pad);
  gst_object_unref (sink);

  bus = gst_element_get_bus (pipeline);
  gst_element_set_state (pipeline, GST_STATE_PLAYING);
  for (;;) {
    GstMessage *msg = gst_bus_timed_pop_filtered (bus, GST_CLOCK_TIME_NONE,
        GST_MESSAGE_EOS | GST_MESSAGE_ERROR | GST_MESSAGE_ELEMENT);
    const GstStructure *s = gst_message_get_structure (msg);
    if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ERROR) {
      GError *e = NULL;
      gst_message_parse_error (msg, &e, NULL);
      g_printerr ("error from %s: %s\n", GST_OBJECT_NAME (GST_MESSAGE_SRC (msg)), e->message);
      g_error_free (e);
      failed = TRUE;
      gst_message_unref (msg);
      break;
    }
    if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_EOS) {
      gst_message_unref (msg);
      break;
    }
    if (s && gst_structure_has_name (s, "rice-batch")) {
      guint64 n = 0, b = 0;
      gdouble pct = 0;
      gst_structure_get_uint64 (s, "singles", &n);
      gst_structure_get_uint64 (s, "broken_count", &b);
      gst_structure_get_double (s, "broken_pct_count", &pct);
      g_print ("batch %u: %" G_GUINT64_FORMAT " kernels, %.2f %% broken\n", batches, n, pct);
      batches++;
      batch_singles += n;
      batch_broken += b;
    }
    gst_message_unref (msg);
  }
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);

  g_print ("frames %u (with a record: %u), singles %" G_GUINT64_FORMAT ", broken %" G_GUINT64_FORMAT
      ", rice-grain ROI metas %" G_GUINT64_FORMAT ", batches %u\n", seen.frames, seen.frames_with_record,
      seen.singles, seen.broken, seen.roi_metas, batches);
  /* What the probe counted is what the batches counted, and each measured kernel has its ROI meta. */
  if (failed || seen.frames == 0 || seen.frames_with_record != seen.frames || batches == 0
      || seen.singles != batch_singles || seen.broken != batch_broken || seen.roi_metas != seen.singles) {
    g_printerr ("read-metadata: the records, ROI metas and batch messages disagree\n");
    return 1;
  }
  return 0;
}
