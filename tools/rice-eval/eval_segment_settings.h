// rice-eval segment: what its command line sets.
#pragma once

#include <string>

#include "length/subpixel_edge.h"
#include "segment/smooth_hybrid_hist.h"

namespace rice_eval::segment_eval {

struct SegmentEvalSettings {
  long images_per_background = 20;  // Exp. 3.6: 20 images of each grain
  long images_per_position = 2;     // Exp. 3.7: 10 positions (thesis: 10 images of each grain)
  double falloff = 0.5;             // illumination fall-off to the corners, both experiments
  double rim_level = 235.0;         // Exp. 3.7: the kernels' rim at full light (185, the body: no rim)
  long timing_frames = 10;
  bool sweep = true;              // Exp. 3.7 at several fall-offs
  bool length_contour = false;    // also score the sub-pixel contour ricelength measures
  rice::SubpixelEdgeParams edge;  // its edge search (--edge-locator)
  long field_images = 2;          // Exp. 3.7 on a full field: images per fall-off (0: skip)
  double smooth_sigma = rice::SmoothHybridHistParams{}.smooth_sigma;  // SMOOTHHYBRIDHIST, in tiles
  bool sigma_sweep = false;  // SMOOTHHYBRIDHIST at several sigmas against GLOBALHIST
  long seed = 1;
  std::string strip_path;        // empty: no strip
  std::string field_image_path;  // empty: no full-field image
};

}  // namespace rice_eval::segment_eval
