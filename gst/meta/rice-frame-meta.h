/* rice-frame-meta.h: the per-frame record of the rice plugin, carried on each
 * buffer as a GstMeta.
 *
 * Installed so that appliances can read what the elements measured without
 * linking anything of ours: the structures are plain C, and the meta API type
 * is looked up by name (it exists once the "rice" plugin is loaded).
 *
 *   RiceFrameMeta *m = gst_buffer_get_rice_frame_meta (buffer);
 *   if (m) for (guint i = 0; i < m->frame->n_objects; i++) {
 *     const RiceObject *o = &m->frame->objects[i];
 *     if (o->status == RICE_OBJECT_STATUS_SINGLE) use (o->length_mm);
 *   }
 *
 * Ownership: the RiceFrame is a GstMiniObject shared by reference between
 * buffer copies (tee, queue, gst_buffer_copy); readers must not modify it.
 * Units: pixels for image coordinates, millimetres for measurements; a
 * measurement that was not made is NaN.
 */
#ifndef RICE_FRAME_META_H
#define RICE_FRAME_META_H

#include <gst/gst.h>

G_BEGIN_DECLS

#define RICE_FRAME_META_API_NAME "RiceFrameMetaAPI"
#define RICE_FRAME_META_IMPL_NAME "RiceFrameMeta"
/* Bumped whenever RiceFrame or RiceObject change layout. */
#define RICE_FRAME_VERSION 3

/* Status of an object after singles detection (thesis §4.2, §3.3.2). */
typedef enum {
  RICE_OBJECT_STATUS_UNKNOWN = 0, /* ricesingles has not run */
  RICE_OBJECT_STATUS_SINGLE = 1,  /* one whole kernel: measured */
  RICE_OBJECT_STATUS_TOUCHING = 2,/* two or more kernels (LWC length, width or corner) */
  RICE_OBJECT_STATUS_EDGE = 3,    /* cut by the frame border */
  RICE_OBJECT_STATUS_CLUMP = 4,   /* obvious clump by area */
  RICE_OBJECT_STATUS_DUST = 5     /* smaller than a kernel fragment */
} RiceObjectStatus;

typedef enum {
  RICE_GRAIN_CLASS_UNKNOWN = 0,
  RICE_GRAIN_CLASS_HEAD = 1,
  RICE_GRAIN_CLASS_BROKEN = 2
} RiceGrainClass;

/* Stages that have filled the record, as bits of RiceFrame.stages. */
typedef enum {
  RICE_STAGE_SEGMENT = 1 << 0,
  RICE_STAGE_SINGLES = 1 << 1,
  RICE_STAGE_LENGTH = 1 << 2,
  RICE_STAGE_CLASSIFY = 1 << 3
} RiceStage;

/* How ricelength turned pixels into millimetres (thesis §3.1): UNIFORM is
 * one scale everywhere (ricecalib pixels-per-mm, or the default 12 px/mm
 * without ricecalib), the others a fitted calibration from ricecalib
 * calibration-file. pixels_per_mm is then the scale at the frame centre. */
typedef enum {
  RICE_CALIBRATION_UNIFORM = 0,
  RICE_CALIBRATION_PRM = 1,
  RICE_CALIBRATION_LSE = 2,
  RICE_CALIBRATION_SLSE = 3,
  RICE_CALIBRATION_BDM = 4
} RiceCalibrationMethod;

typedef struct {
  guint32 id;               /* index of the object in its frame */
  gint32 status;            /* RiceObjectStatus */
  gint32 grain_class;       /* RiceGrainClass */
  gint32 touches_edge;      /* 1 if any pixel lies on the frame border */
  gint32 bbox_x, bbox_y, bbox_width, bbox_height; /* pixels */
  gdouble centroid_x, centroid_y;                 /* pixels */
  gdouble area_px;          /* pixel count of the filled object */
  gdouble length_mm;        /* NaN unless measured (singles) */
  gdouble width_mm;
  gdouble area_mm2;
  gdouble p_broken;         /* posterior probability of broken; NaN unless classified */
  gdouble length_x0, length_y0, length_x1, length_y1; /* measured length line, pixels */
  guint32 contour_offset;   /* first point of the outer contour in RiceFrame.contour_xy */
  guint32 contour_length;   /* number of contour points */
  gdouble perimeter_mm;     /* outline length, set by ricelength (NaN for the objects it does not
                               measure; 0 before it ran). Since RICE_FRAME_VERSION 2. */
} RiceObject;

typedef struct {
  GstMiniObject mini_object;
  guint32 version;          /* RICE_FRAME_VERSION */
  guint32 stages;           /* RiceStage bits */
  guint64 frame_index;      /* 0-based index of the buffer in the stream (ricesegment's count) */
  gint32 width, height;     /* frame size in pixels */
  gdouble pixels_per_mm;    /* scale used by ricelength (at the frame centre when calibrated), 0 before it ran */
  gdouble threshold_mm;     /* broken-length threshold tau used by riceclassify, 0 before it ran */
  guint n_objects;
  RiceObject *objects;
  guint n_points;
  gint32 *contour_xy;       /* n_points (x, y) pairs, 8-connected outer contours */
  gdouble head_length_mm;   /* whole-kernel length riceclassify used (tau's reference), 0 before it ran */
  guint32 calibration_method; /* how ricelength turned pixels into mm: RiceCalibrationMethod */
  guint32 head_length_settled; /* 1 when head_length_mm is fixed or head-length-auto has settled; 0 while it
                                  learns (set by riceclassify). Since RICE_FRAME_VERSION 3. */
  guint32 classes_by_length;   /* 1 when every class in the frame is the length rule's at threshold_mm
                                  (ricebatch may re-decide them at its batch's tau). Since version 3. */
  /* Since RICE_FRAME_VERSION 3: the Length-Width-Corner limits ricesingles
   * used on this frame (0 before it ran), and whether they were learned from
   * the flow (1) or are the fixed ones (0: limits=fixed, or too few
   * candidates seen yet). */
  gdouble singles_max_length_mm;
  gdouble singles_max_width_mm;
  gint32 singles_limits_learned;
} RiceFrame;

typedef struct {
  GstMeta meta;
  RiceFrame *frame;
} RiceFrameMeta;

/* The meta API type, 0 if the rice plugin has not been loaded yet. */
static inline GType rice_frame_meta_api_get_type_by_name (void)
{
  return g_type_from_name (RICE_FRAME_META_API_NAME);
}

static inline RiceFrameMeta *gst_buffer_get_rice_frame_meta (GstBuffer * buffer)
{
  GType api = rice_frame_meta_api_get_type_by_name ();
  return api ? (RiceFrameMeta *) gst_buffer_get_meta (buffer, api) : NULL;
}

/* Contour point i (0 <= i < o->contour_length) of object o. */
static inline void rice_object_contour_point (const RiceFrame * f, const RiceObject * o,
    guint i, gint * x, gint * y)
{
  const gint32 *p = f->contour_xy + 2 * (gsize) (o->contour_offset + i);
  *x = p[0];
  *y = p[1];
}

G_END_DECLS

#endif /* RICE_FRAME_META_H */
