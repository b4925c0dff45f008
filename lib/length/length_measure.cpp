#include "length_measure.h"

#include <cmath>
#include <stdexcept>

#include "chords.h"
#include "enclosing_box.h"
#include "principal_axis.h"

namespace rice {

double pixel_extent_along(cv::Point2d direction) {
  const double norm = std::hypot(direction.x, direction.y);
  if (norm == 0.0) return 1.0;
  return (std::abs(direction.x) + std::abs(direction.y)) / norm;
}

LengthMeasure measure_length(ContourView contour, LengthDefinition definition) {
  if (contour.empty()) throw std::invalid_argument("measure_length: contour is empty");
  switch (definition) {
    case LengthDefinition::principal_axis:
    case LengthDefinition::parallel_principal_axis:
    case LengthDefinition::longest_centroid_chord: return measure_length(pixel_square_outline(contour), definition);
    default: return measure_length(pixel_square_points(contour), definition);
  }
}

LengthMeasure measure_length(const PlaneOutline& outline, LengthDefinition definition) {
  if (outline.points.empty()) throw std::invalid_argument("measure_length: the outline has no point");
  switch (definition) {
    case LengthDefinition::principal_axis: {
      const AxisMeasure axis = parallel_principal_axis(outline);
      const cv::Point2d along(std::cos(axis.angle_rad), std::sin(axis.angle_rad));
      LengthMeasure m;
      m.length = axis.inertia_length;
      m.end0 = axis.centroid - 0.5 * m.length * along;
      m.end1 = axis.centroid + 0.5 * m.length * along;
      return m;
    }
    case LengthDefinition::parallel_principal_axis: {
      const AxisMeasure axis = parallel_principal_axis(outline);
      LengthMeasure m;
      m.length = axis.length;
      m.end0 = axis.length_end0;
      m.end1 = axis.length_end1;
      return m;
    }
    case LengthDefinition::longest_chord: return longest_chord(outline);
    case LengthDefinition::longest_centroid_chord: return longest_centroid_chord(outline);
    case LengthDefinition::rotating_calipers: return rotating_calipers(outline);
    case LengthDefinition::bounding_box: return bounding_box(outline);
    case LengthDefinition::minimum_bounding_box: return minimum_bounding_box(outline);
  }
  throw std::invalid_argument("measure_length: unknown length definition");
}

}  // namespace rice
