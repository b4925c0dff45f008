/* GstRiceStage: the abstract base of the measuring elements. It owns what is
 * the same in each of them: GRAY8 and GRAY16_LE pad templates (the buffer
 * format is GST_VIDEO_FILTER(stage)->in_info), the caps checks that name
 * the accepted formats, in-place operation, and the lookup of the per-frame
 * record left by the stages upstream. A subclass implements process(). */
#pragma once

#include <gst/video/gstvideofilter.h>

#include "calib/calibration.h"
#include "meta/rice-frame-meta.h"

G_BEGIN_DECLS

#define GST_TYPE_RICE_STAGE (gst_rice_stage_get_type())
G_DECLARE_DERIVABLE_TYPE(GstRiceStage, gst_rice_stage, GST, RICE_STAGE, GstVideoFilter)

struct _GstRiceStageClass {
  GstVideoFilterClass parent_class;
  /* Called for each buffer (writable, in place). */
  GstFlowReturn (*process)(GstRiceStage* stage, GstBuffer* buffer);
};

/* The buffer's record, writable, or NULL after posting an element error that
 * says which element must run upstream. */
RiceFrame* gst_rice_stage_require_frame(GstRiceStage* stage, GstBuffer* buffer);

/* The buffer's pixel-to-mm mapping. ricecalib owns it and attaches it to every
 * frame (uniform, pixels-per-mm, or fitted, calibration-file). Without
 * ricecalib upstream this attaches the default uniform scale
 * (rice::kDefaultPixelsPerMm) to the buffer, so that the stages downstream
 * measure at the same scale, and the first stage to do so posts one warning
 * naming ricecalib. The reference lives as long as the buffer's meta. */
const rice::Calibration& gst_rice_stage_frame_calibration(GstRiceStage* stage, GstBuffer* buffer);

G_END_DECLS
