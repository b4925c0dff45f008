#include "kernel_measure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "length_measure.h"
#include "perimeter.h"
#include "principal_axis.h"

namespace rice {

namespace {

// Eq. 4.13: area_px pixels of calibrated area d_g d_h each. The mean pixel
// area over the region is taken at the sigma points centroid +- sqrt(2
// lambda_i) v_i of the region's pixel covariance (exact for a quadratic
// pixel area, whose mean over the region is a(c) + tr(H S) / 2).
double calibrated_area_mm2(double area_px, const PlaneOutline& outline_px, const Calibration& calibration) {
  const cv::Matx22d& s = outline_px.covariance;
  const double half_sum = 0.5 * (s(0, 0) + s(1, 1));
  const double root = std::hypot(0.5 * (s(0, 0) - s(1, 1)), s(0, 1));
  const double lambda[2] = {half_sum + root, std::max(0.0, half_sum - root)};
  const double angle = 0.5 * std::atan2(2.0 * s(0, 1), s(0, 0) - s(1, 1));
  const cv::Point2d v[2] = {{std::cos(angle), std::sin(angle)}, {-std::sin(angle), std::cos(angle)}};
  double sum = 0.0;
  for (int i = 0; i < 2; ++i) {
    const cv::Point2d offset = std::sqrt(2.0 * lambda[i]) * v[i];
    sum += calibration.pixel_area_mm2(outline_px.centroid_px + offset) +
           calibration.pixel_area_mm2(outline_px.centroid_px - offset);
  }
  return area_px * 0.25 * sum;
}

KernelMeasure measure_outline(const PlaneOutline& outline_mm, const KernelMeasureParams& params) {
  const AxisMeasure axis = parallel_principal_axis(outline_mm);
  KernelMeasure m;
  LengthMeasure length;
  if (params.definition == LengthDefinition::parallel_principal_axis) {
    length.length = axis.length;
    length.end0 = axis.length_end0;
    length.end1 = axis.length_end1;
  } else {
    length = measure_length(outline_mm, params.definition);
  }
  m.length_mm = length.length;
  m.length_end0 = outline_mm.to_image_px(length.end0);
  m.length_end1 = outline_mm.to_image_px(length.end1);
  m.width_mm = axis.width;
  return m;
}

// The contour's mean point (image pixels): where the local scale is taken.
cv::Point2d mean_point(ContourView contour) {
  double x = 0.0, y = 0.0;
  for (const cv::Point& p : contour) x += p.x, y += p.y;
  return {x / static_cast<double>(contour.size), y / static_cast<double>(contour.size)};
}

}  // namespace

int corner_side_points_at(double pixels_per_mm, int side_points, double max_side_mm) {
  if (!(max_side_mm > 0.0) || !(pixels_per_mm > 0.0) || !std::isfinite(pixels_per_mm)) return side_points;
  constexpr int kMinSidePoints = 4;  // restore_corners' straightness test fits two points to each half
  const double reach = std::round(max_side_mm * pixels_per_mm);
  if (reach >= side_points) return side_points;
  return std::min(side_points, std::max(kMinSidePoints, static_cast<int>(reach)));
}

KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params) {
  if (!(params.pixels_per_mm > 0.0) || !std::isfinite(params.pixels_per_mm))
    throw std::invalid_argument("pixels_per_mm must be a finite number > 0");
  return measure_kernel(contour, area_px, params, Calibration::uniform(params.pixels_per_mm));
}

KernelMeasure measure_kernel(const cv::Mat& gray, ContourView contour, double area_px,
                             const KernelMeasureParams& params) {
  if (!(params.pixels_per_mm > 0.0) || !std::isfinite(params.pixels_per_mm))
    throw std::invalid_argument("pixels_per_mm must be a finite number > 0");
  return measure_kernel(gray, contour, area_px, params, Calibration::uniform(params.pixels_per_mm));
}

KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params,
                             const Calibration& calibration) {
  if (contour.empty()) throw std::invalid_argument("measure_kernel: the contour is empty");
  const PlaneOutline outline_px = pixel_square_outline(contour);
  const PlaneOutline outline_mm = to_millimetres(outline_px, calibration);
  KernelMeasure m = measure_outline(outline_mm, params);
  m.area_mm2 = calibrated_area_mm2(area_px, outline_px, calibration);
  m.perimeter_mm = perimeter(contour, outline_mm.cell);
  return m;
}

KernelMeasure measure_kernel(const cv::Mat& gray, ContourView contour, double area_px,
                             const KernelMeasureParams& params, const Calibration& calibration) {
  if (params.boundary == BoundaryModel::pixel_squares) return measure_kernel(contour, area_px, params, calibration);
  if (contour.empty()) throw std::invalid_argument("measure_kernel: the contour is empty");
  SubpixelEdgeParams edge = params.edge;
  if (edge.restore_corners && params.corner_side_max_mm > 0.0)
    edge.corner_side_points = corner_side_points_at(calibration.pixels_per_mm_at(mean_point(contour)),
                                                    edge.corner_side_points, params.corner_side_max_mm);
  const std::vector<cv::Point2d> edge_px = refine_boundary_to_edge(gray, contour, edge);
  PlaneOutline outline_mm;
  try {
    outline_mm = edge_outline(edge_px, calibration);
  } catch (const std::invalid_argument&) {
    // Fewer than 3 points or no area (a one- or two-pixel-thin object): its
    // pixel squares are all there is to measure.
    return measure_kernel(contour, area_px, params, calibration);
  }
  KernelMeasure m = measure_outline(outline_mm, params);
  // A uniform scale needs no region for eq. 4.13 (every pixel has the same area).
  m.area_mm2 = calibration.method() == CalibrationMethod::uniform
                   ? area_px * calibration.pixel_area_mm2(outline_mm.centroid_px)
                   : calibrated_area_mm2(area_px, pixel_square_outline(contour), calibration);
  m.perimeter_mm = polygon_perimeter(outline_mm.points);
  return m;
}

}  // namespace rice
