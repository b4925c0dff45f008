// Length-Width-Corner single-kernel detector (§4.2).
#pragma once

#include "../core/object.h"

namespace rice {

struct LwcParams {
  double max_length_mm = 8.2;      // §4.2 Exp. 4.4: variety-independent length
  double max_width_mm = 2.7;       // §4.2 Exp. 4.4: variety-independent width
  double corner_threshold = 0.75;  // §4.2: window coverage above which a perimeter pixel is a corner
  int corner_window = 7;           // §4.2: 7x7 sliding window
  double pixels_per_mm = 12.0;     // uncalibrated scale for the rough L and W
};

struct LwcResult {
  bool single = false;
  double length_px = 0.0;     // rough PARALLELPRINCIPALAXIS length
  double width_px = 0.0;
  int corner_count = 0;       // perimeter pixels whose window coverage exceeded the threshold
  double max_corner_coverage = 0.0;  // largest window coverage over the perimeter pixels, in [0, 1]: the object
                                     // has a corner at any threshold below it (parameter sweeps, Exp. 4.3)
  bool too_long = false;
  bool too_wide = false;
};

// Decides whether the object bounded by contour is one kernel. Throws
// std::invalid_argument for invalid parameters.
LwcResult detect_single(ContourView contour, const LwcParams& params);

}  // namespace rice
