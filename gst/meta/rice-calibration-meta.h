/* The camera calibration carried on each buffer by ricecalib (mode=apply),
 * read by ricelength to measure contours in millimetres (thesis §3.0.1:
 * calibrate the contour, not the image).
 *
 * Plugin-side and not installed: it holds a C++ rice::Calibration. Copies
 * share it (the calibration is immutable); a videoscale downstream of
 * ricecalib rescales it (rice::Calibration::scaled), so measures stay in the
 * calibrated millimetres; other transforms (crop, rotate) drop it. */
#pragma once

#include <gst/gst.h>

#include "calib/calibration.h"

#define RICE_CALIBRATION_META_API_NAME "RiceCalibrationMetaAPI"
#define RICE_CALIBRATION_META_IMPL_NAME "RiceCalibrationMeta"

struct RiceCalibrationMeta {
  GstMeta meta;
  const rice::Calibration* calibration;  // owned
};

GType rice_calibration_meta_api_get_type(void);
const GstMetaInfo* rice_calibration_meta_get_info(void);

/* Attaches a copy of calibration to buffer (writable), replacing any there. */
void rice_buffer_set_calibration(GstBuffer* buffer, const rice::Calibration& calibration);

/* The buffer's calibration, or NULL when no ricecalib ran upstream. */
const rice::Calibration* rice_buffer_get_calibration(GstBuffer* buffer);
