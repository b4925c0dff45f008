/* Plugin-side functions of the per-frame record: registration, creation,
 * copy-on-write, and the standard GstVideoRegionOfInterestMeta view of it.
 * Not installed: appliances read the record through rice-frame-meta.h. */
#pragma once

#include <gst/gst.h>
#include <gst/video/video.h>

#include <vector>

#include "core/object.h"
#include "io/report_fields.h"
#include "rice-frame-meta.h"
#include "segment/post_filters.h"

GType rice_frame_get_type(void);
GType rice_frame_meta_api_get_type(void);
const GstMetaInfo* rice_frame_meta_get_info(void);

/* A new record holding the segmented objects (stage SEGMENT). */
RiceFrame* rice_frame_new(guint64 frame_index, gint width, gint height,
                          const std::vector<rice::SegmentedObject>& objects);

static inline RiceFrame* rice_frame_ref(RiceFrame* f) {
  return (RiceFrame*)gst_mini_object_ref(GST_MINI_OBJECT_CAST(f));
}
static inline void rice_frame_unref(RiceFrame* f) { gst_mini_object_unref(GST_MINI_OBJECT_CAST(f)); }

/* Attaches frame (taking ownership) to buffer, replacing any record already there. */
RiceFrameMeta* rice_buffer_set_frame(GstBuffer* buffer, RiceFrame* frame);

/* The buffer's record made exclusive to this buffer, so a stage may modify it
 * without changing what another branch of a tee sees. NULL if none. */
RiceFrame* rice_buffer_get_writable_frame(GstBuffer* buffer);

/* The contour of object o as a view into the frame's point array. */
rice::ContourView rice_frame_object_contour(const RiceFrame* f, const RiceObject* o);

rice::ObjectStatus rice_object_status(const RiceObject* o);
rice::GrainClass rice_object_class(const RiceObject* o);

/* What the object line (grains-location of ricebatch, the kernels topic of
 * ricepublish) says about object o of frame f; pts_ns -1 for no timestamp. */
rice::ObjectRecord rice_object_record(const RiceFrame* f, const RiceObject* o, int64_t pts_ns);

/* Replaces the buffer's "rice-grain" region-of-interest metas with one per
 * measured kernel of frame, each with a "rice-grain" and a "detection"
 * parameter structure (the latter as Intel DL Streamer's tools expect). */
void rice_buffer_sync_roi_metas(GstBuffer* buffer, const RiceFrame* frame);

/* Simulator truth (GstCustomMeta "RiceSimTruthMeta" holding a structure
 * "rice-sim-truth": singles (uint), broken-singles (uint), kernels (list of
 * "rice-sim-kernel" structures)). */
void rice_sim_truth_meta_register(void);
GstStructure* rice_buffer_add_sim_truth(GstBuffer* buffer);
const GstStructure* rice_buffer_get_sim_truth(GstBuffer* buffer);
