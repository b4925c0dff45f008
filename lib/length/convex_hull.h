// The convex hull of a set of points in the plane, in double precision and,
// for the outlines the chain measures, in linear time.
//
// The vertices are those of the exact hull up to double rounding in the
// orientation tests (no three consecutive vertices collinear, repeated points
// once), counter-clockwise (a positive shoelace sum, x to the right and y
// up), and they start where cv::convexHull(points, indices, false, false)
// starts them: at the vertex with the smallest input index if the indices
// then run ascending round the hull, at the largest if they run descending
// (as they do for an outline traced in order), else at the last point in
// (x, y) order. OpenCV finds its hull on float coordinates, so where float
// rounding decides whether a nearly collinear point is a vertex the two can
// differ by that point; on every other input they give the same vertices in
// the same order (tests/lib/test_convex_hull.cpp).
//
// Linear for an outline in order: the line through the first and the last
// point in (x, y) order splits the points into those that can only be on the
// lower chain and those that can only be on the upper one; taken round the
// outline from its first point, each side comes nearly sorted, so an
// insertion sort orders it (std::sort takes over where it would move too
// much); points that bend the wrong way between their neighbours are dropped
// without a branch; and Andrew's monotone chain takes one pass over the rest.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice {

// Indices into points of the hull's vertices, as described above. Fewer than
// three distinct points give the distinct points (one, or two in that order);
// an empty set gives none. Throws std::invalid_argument for a point that is
// not finite.
std::vector<int> convex_hull_indices(const std::vector<cv::Point2d>& points);

}  // namespace rice
