// Length-Width-Corner single-kernel detector (§4.2).
#pragma once

#include "../core/object.h"

namespace rice {

struct LwcParams {
  double max_length_mm = 8.2;      // §4.2 Exp. 4.4: variety-independent length
  double max_width_mm = 2.7;       // §4.2 Exp. 4.4: variety-independent width
  double corner_threshold = 0.75;  // §4.2: window coverage above which a perimeter pixel is a corner
  // The corner test's sliding window, pixels on a side, odd; 0 (the
  // default): corner_window_at the object's scale, the thesis's 7 x 7 kept in
  // millimetres where the frame is finer than its 12 px/mm.
  int corner_window = 0;
};

// The corner window for an object seen at pixels_per_mm: §4.2's 7 x 7 pixels
// at 12 px/mm and coarser, and above that the odd size nearest to the same
// 0.58 mm (9 from 13.7 px/mm, 11 at 18 and 20, 13 at 22). A 7-pixel window at
// a finer scale spans less of the kernel and reads the pixel-scale jag of a
// real outline, and the notches of broken pieces, as junctions: on the
// real-kernel scene at 20 px/mm, 11 x 11 raises singles recall from
// 0.965-0.987 to 0.981-0.996 with no more false singles (docs/singles.md,
// "The corner window and the scale"). Below 12 px/mm a smaller window has too
// few pixels (5 x 5 at 8 px/mm loses 2-7 % of the singles), so 7 stays.
// Throws std::invalid_argument for a scale that is not a positive number.
int corner_window_at(double pixels_per_mm);

struct LwcResult {
  bool single = false;
  double length_px = 0.0;     // rough PARALLELPRINCIPALAXIS length
  double width_px = 0.0;
  double length_mm = 0.0;     // the same at the object's scale
  double width_mm = 0.0;
  int corner_window = 0;      // the corner test's window used, pixels on a side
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
