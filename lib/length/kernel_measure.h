// The millimetre measures of one single kernel, as ricelength reports them.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"
#include "length_definition.h"

namespace rice {

struct KernelMeasureParams {
  double pixels_per_mm = 12.0;  // uncalibrated scale (§4.2: 99 px for 8.2 mm); replaced by calibration later
  // §3.4 recommends PARALLELPRINCIPALAXIS (Exp. 3.8/3.9, Table 3.10-3.12); docs/length.md has ours.
  LengthDefinition definition = LengthDefinition::parallel_principal_axis;
};

struct KernelMeasure {
  double length_mm = not_measured();     // by params.definition (§2.4)
  double width_mm = not_measured();      // extent along the minor axis of the ellipse of inertia
  double area_mm2 = not_measured();      // pixel area over the square of the scale
  double perimeter_mm = not_measured();  // outline length (perimeter.h)
  cv::Point2d length_end0;               // the length line, image pixels
  cv::Point2d length_end1;
};

// Throws std::invalid_argument for a non-positive scale or an empty contour.
KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params);

}  // namespace rice
