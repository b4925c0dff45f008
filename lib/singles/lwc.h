// Length-Width-Corner single-kernel detector (§4.2).
#pragma once

#include "../core/object.h"

namespace rice {

struct LwcParams {
  double max_length_mm = 8.2;      // §4.2 Exp. 4.4: variety-independent length
  double max_width_mm = 2.7;       // §4.2 Exp. 4.4: variety-independent width
  double corner_threshold = 0.75;  // §4.2: window coverage above which a perimeter pixel is a corner
  int corner_window = 7;           // §4.2: 7x7 sliding window
};

struct LwcResult {
  bool single = false;
  double length_px = 0.0;     // rough PARALLELPRINCIPALAXIS length
  double width_px = 0.0;
  double length_mm = 0.0;     // the same at the object's scale
  double width_mm = 0.0;
  int corner_count = 0;       // perimeter pixels whose window coverage exceeded the threshold
  double max_corner_coverage = 0.0;  // largest window coverage over the perimeter pixels, in [0, 1]: the object
                                     // has a corner at any threshold below it (parameter sweeps, Exp. 4.3)
  bool too_long = false;
  bool too_wide = false;
};

// Decides whether the object bounded by contour is one kernel, its rough
// length and width turned into mm at pixels_per_mm, the scale where the
// object lies (Calibration::pixels_per_mm_at its centre; §4.2: the rough
// length needs no finer calibration). Throws std::invalid_argument for
// invalid parameters or a scale that is not a positive number.
LwcResult detect_single(ContourView contour, const LwcParams& params, double pixels_per_mm);

}  // namespace rice
