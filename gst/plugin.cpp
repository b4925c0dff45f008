/* The "rice" plugin: broken-rice measurement elements. */
#include <gst/gst.h>

#include "gstricecalib.h"
#include "gstriceclassify.h"
#include "gstricebatch.h"
#include "gstricehealth.h"
#include "gstricelength.h"
#include "gstriceoverlay.h"
#include "gstricepublish.h"
#include "gstricesegment.h"
#include "gstricesimsrc.h"
#include "gstricesingles.h"
#include "meta/rice-calibration-meta.h"
#include "meta/rice-frame-meta-impl.h"
#include "meta/rice-health-meta.h"

#ifndef PACKAGE
#define PACKAGE "rice-broken"
#endif

static gboolean plugin_init(GstPlugin* plugin) {
  // Register the meta API type so that appliances can look it up by name.
  rice_frame_meta_get_info();
  rice_sim_truth_meta_register();
  rice_calibration_meta_get_info();
  rice_health_meta_get_info();
  gboolean ok = FALSE;
  ok |= GST_ELEMENT_REGISTER(ricecalib, plugin);
  ok |= GST_ELEMENT_REGISTER(ricesegment, plugin);
  ok |= GST_ELEMENT_REGISTER(ricesingles, plugin);
  ok |= GST_ELEMENT_REGISTER(ricelength, plugin);
  ok |= GST_ELEMENT_REGISTER(riceclassify, plugin);
  ok |= GST_ELEMENT_REGISTER(ricebatch, plugin);
  ok |= GST_ELEMENT_REGISTER(ricesimsrc, plugin);
  ok |= GST_ELEMENT_REGISTER(riceoverlay, plugin);
  ok |= GST_ELEMENT_REGISTER(ricepublish, plugin);
  ok |= GST_ELEMENT_REGISTER(ricehealth, plugin);
  return ok;
}

GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, rice, "Broken-rice measurement on-line: segmentation, "
                  "single-kernel detection, length, classification and batch statistics",
                  plugin_init, "0.1.0", "LGPL", "rice-broken", "(not published yet)")
