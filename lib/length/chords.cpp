#include "chords.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "convex_hull.h"

namespace rice {

namespace {

// Indices of the convex hull's vertices of the outline's points (convex_hull.h);
// every index where there is no hull.
std::vector<int> hull_indices(const std::vector<cv::Point2d>& points) {
  std::vector<int> hull;
  if (points.size() >= 3) hull = convex_hull_indices(points);
  if (hull.empty()) {
    for (size_t i = 0; i < points.size(); ++i) hull.push_back(static_cast<int>(i));
  }
  return hull;
}

// The chord p -> q grown by half a cell's extent along it at each end.
LengthMeasure grown_chord(const PlaneOutline& outline, cv::Point2d p, cv::Point2d q) {
  const cv::Point2d d = q - p;
  const double norm = std::hypot(d.x, d.y);
  const cv::Point2d unit = norm > 0.0 ? d / norm : cv::Point2d(1.0, 0.0);
  const double extent = outline.cell_extent_along(unit);
  LengthMeasure m;
  m.length = norm + extent;
  m.end0 = p - 0.5 * extent * unit;
  m.end1 = q + 0.5 * extent * unit;
  return m;
}

}  // namespace

LengthMeasure longest_chord(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("longest_chord: contour is empty");
  return longest_chord(pixel_square_points(contour));
}

LengthMeasure longest_chord(const PlaneOutline& outline) {
  if (outline.points.empty()) throw std::invalid_argument("longest_chord: the outline has no point");
  const std::vector<cv::Point2d>& pts = outline.points;
  const std::vector<int> hull = hull_indices(pts);
  LengthMeasure best = grown_chord(outline, pts[static_cast<size_t>(hull[0])], pts[static_cast<size_t>(hull[0])]);
  for (size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2d p = pts[static_cast<size_t>(hull[i])];
    for (size_t j = i + 1; j < hull.size(); ++j) {
      const cv::Point2d d = pts[static_cast<size_t>(hull[j])] - p;
      const double norm = std::hypot(d.x, d.y);
      if (norm == 0.0) continue;
      if (norm + outline.cell_extent_along(d / norm) > best.length)
        best = grown_chord(outline, p, pts[static_cast<size_t>(hull[j])]);
    }
  }
  return best;
}

LengthMeasure longest_centroid_chord(ContourView contour, cv::Point2d centroid) {
  if (contour.empty()) throw std::invalid_argument("longest_centroid_chord: contour is empty");
  PlaneOutline outline = pixel_square_points(contour);
  outline.centroid = centroid;
  return longest_centroid_chord(outline);
}

LengthMeasure longest_centroid_chord(const PlaneOutline& outline) {
  if (outline.points.empty()) throw std::invalid_argument("longest_centroid_chord: the outline has no point");
  const std::vector<cv::Point2d>& pts = outline.points;
  const cv::Point2d centroid = outline.centroid;
  double best_length = -1.0;
  double closest_miss = std::numeric_limits<double>::infinity();
  LengthMeasure best = grown_chord(outline, pts[0], pts[0]);
  LengthMeasure closest = best;
  for (size_t i = 0; i < pts.size(); ++i) {
    const cv::Point2d p = pts[i];
    for (size_t j = i + 1; j < pts.size(); ++j) {
      const cv::Point2d d = pts[j] - p;
      const double norm = std::hypot(d.x, d.y);
      if (norm == 0.0) continue;
      // Distance from the centroid to the line through p and q.
      const cv::Point2d r = centroid - p;
      const double miss = std::abs(d.x * r.y - d.y * r.x) / norm;
      if (miss <= outline.centroid_tolerance) {
        const double length = norm + outline.cell_extent_along(d / norm);
        if (length > best_length) {
          best_length = length;
          best = grown_chord(outline, p, pts[j]);
        }
      } else if (best_length < 0.0 && miss < closest_miss) {
        closest_miss = miss;
        closest = grown_chord(outline, p, pts[j]);
      }
    }
  }
  if (best_length >= 0.0) return best;
  return pts.size() == 1 || closest_miss == std::numeric_limits<double>::infinity() ? best : closest;
}

}  // namespace rice
