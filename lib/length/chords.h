// LONGESTCHORD and LONGESTCENTROIDCHORD (§2.4, Fig. 2.6): chords between two
// boundary pixels.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "length_measure.h"
#include "plane_outline.h"

namespace rice {

// The longest chord between two boundary pixel centres, grown by one pixel's
// extent along it (length_measure.h), i.e. the maximum over pairs (p, q) of
// |p - q| + |cos| + |sin| of the direction p -> q. The pairs are taken over
// the convex hull's vertices, which hold the maximum. A single pixel gives 1.
// Throws std::invalid_argument for an empty contour.
LengthMeasure longest_chord(ContourView contour);

// The longest chord between two boundary pixel centres whose line passes
// within half a pixel of centroid (the region's centre of mass), grown by one
// pixel's extent along it. If no pair passes that close (not for an object
// whose boundary surrounds its centroid), the pair whose line passes closest
// is taken. Throws std::invalid_argument for an empty contour.
LengthMeasure longest_centroid_chord(ContourView contour, cv::Point2d centroid);

// The same on an outline in any measuring plane (plane_outline.h): chords
// between its points grown by one cell's extent along them (none on a
// sub-pixel boundary), in the plane's units. The centroid chord passes within
// outline.centroid_tolerance (half a pixel) of outline.centroid.
LengthMeasure longest_chord(const PlaneOutline& outline);
LengthMeasure longest_centroid_chord(const PlaneOutline& outline);

}  // namespace rice
