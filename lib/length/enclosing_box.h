// Enclosing length measures (§2.4, Fig. 2.7): ROTATINGCALIPERS (Feret
// diameter), BOUNDINGBOX and MINIMUMBOUNDINGBOX, all of the object's pixel
// squares.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "length_measure.h"
#include "plane_outline.h"

namespace rice {

// Convex hull of the corners of the boundary pixels' squares (pixel (x, y)
// covers [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5]). Throws
// std::invalid_argument for an empty contour.
std::vector<cv::Point2d> pixel_square_hull(ContourView contour);

// Feret diameter of the pixel squares: the widest opening of a caliper around
// the object, the largest distance between two hull vertices (hull_diameter
// below). For a w x h pixel rectangle: sqrt(w^2 + h^2).
LengthMeasure rotating_calipers(ContourView contour);

// Longer side of the axis-aligned box around the pixel squares: max(w, h) of
// cv::boundingRect. end0/end1 span the box's middle line along that side.
LengthMeasure bounding_box(ContourView contour);

// Longer side of the minimum-area rectangle around the pixel squares
// (Toussaint's rotating rectangle). end0/end1 span the
// rectangle's middle line along that side. The rectangle is found in double
// precision over the hull's edge directions (Freeman and Shapira 1975: one
// side lies on a hull edge), which is what cv::minAreaRect does in float.
LengthMeasure minimum_bounding_box(ContourView contour);

// The same on an outline in any measuring plane (plane_outline.h), in its
// units: the cells are the parallelograms outline.cell spans (pixel squares in
// image pixels, their images through the Jacobian in millimetres, nothing on a
// sub-pixel boundary). cell_hull is their convex hull; the bounding box is
// aligned with the plane's axes.
std::vector<cv::Point2d> cell_hull(const PlaneOutline& outline);
LengthMeasure rotating_calipers(const PlaneOutline& outline);

// The diameter of a convex polygon (its vertices in either orientation, as
// cv::convexHull returns them): the largest distance between two vertices,
// found by the rotating-calipers sweep over antipodal pairs (O(n)); the same
// length as comparing every pair, and the same ends (the first such pair in
// vertex order) unless two pairs' lengths differ by less than their rounding.
// Throws std::invalid_argument for no vertex.
LengthMeasure hull_diameter(const std::vector<cv::Point2d>& hull);
LengthMeasure bounding_box(const PlaneOutline& outline);
LengthMeasure minimum_bounding_box(const PlaneOutline& outline);

}  // namespace rice
