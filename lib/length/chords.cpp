#include "chords.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace rice {

namespace {

std::vector<cv::Point> hull_of(ContourView contour) {
  std::vector<cv::Point> points(contour.begin(), contour.end());
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  if (hull.empty()) hull.push_back(contour[0]);
  return hull;
}

// The chord p -> q grown by half a pixel's extent at each end.
LengthMeasure grown_chord(cv::Point2d p, cv::Point2d q) {
  const cv::Point2d d = q - p;
  const double norm = std::hypot(d.x, d.y);
  const double extent = pixel_extent_along(d);
  const cv::Point2d unit = norm > 0.0 ? d / norm : cv::Point2d(1.0, 0.0);
  LengthMeasure m;
  m.length = norm + extent;
  m.end0 = p - 0.5 * extent * unit;
  m.end1 = q + 0.5 * extent * unit;
  return m;
}

}  // namespace

LengthMeasure longest_chord(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("longest_chord: contour is empty");
  const std::vector<cv::Point> hull = hull_of(contour);
  LengthMeasure best = grown_chord(hull[0], hull[0]);
  for (size_t i = 0; i < hull.size(); ++i) {
    for (size_t j = i + 1; j < hull.size(); ++j) {
      const cv::Point d = hull[j] - hull[i];
      const double norm = std::hypot(d.x, d.y);
      if (norm + pixel_extent_along(d) > best.length) best = grown_chord(hull[i], hull[j]);
    }
  }
  return best;
}

LengthMeasure longest_centroid_chord(ContourView contour, cv::Point2d centroid) {
  if (contour.empty()) throw std::invalid_argument("longest_centroid_chord: contour is empty");
  constexpr double kHalfPixel = 0.5;
  double best_length = -1.0;
  double closest_miss = std::numeric_limits<double>::infinity();
  LengthMeasure best = grown_chord(contour[0], contour[0]);
  LengthMeasure closest = best;
  for (size_t i = 0; i < contour.size; ++i) {
    const cv::Point2d p = contour[i];
    for (size_t j = i + 1; j < contour.size; ++j) {
      const cv::Point2d d = cv::Point2d(contour[j]) - p;
      const double norm = std::hypot(d.x, d.y);
      if (norm == 0.0) continue;
      // Distance from the centroid to the line through p and q.
      const cv::Point2d r = centroid - p;
      const double miss = std::abs(d.x * r.y - d.y * r.x) / norm;
      const double length = norm + pixel_extent_along(d);
      if (miss <= kHalfPixel) {
        if (length > best_length) {
          best_length = length;
          best = grown_chord(p, contour[j]);
        }
      } else if (best_length < 0.0 && miss < closest_miss) {
        closest_miss = miss;
        closest = grown_chord(p, contour[j]);
      }
    }
  }
  if (best_length >= 0.0) return best;
  return contour.size == 1 || closest_miss == std::numeric_limits<double>::infinity() ? best : closest;
}

}  // namespace rice
