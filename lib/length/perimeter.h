// Perimeter of an object from its 8-connected boundary trace.
#pragma once

#include "../core/object.h"

namespace rice {

// Length of the object's outline, in pixels. The boundary pixel centres are an
// 8-connected chain; its length is estimated with the corner-count estimator
// of Vossepoel and Smeulders (1982): 0.980 per axial step, 1.406 per
// diagonal step, -0.091 per change of direction, which is unbiased for
// straight edges over all orientations (the plain 1 and sqrt(2) per step
// overestimates them by up to 8 %). The outline runs half a pixel outside the
// boundary pixel centres, which adds 2 pi x 0.5 = pi for a closed convex
// outline, so pi is added. A contour that is not a unit-step trace (polygon
// vertices) is measured as the polygon plus pi. Throws std::invalid_argument
// for an empty contour.
double perimeter_px(ContourView contour);

}  // namespace rice
