// The millimetre measures of one single kernel, as ricelength reports them.
#pragma once

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

struct KernelMeasureParams {
  double pixels_per_mm = 12.0;  // uncalibrated scale (§4.2: 99 px for 8.2 mm); replaced by calibration later
};

struct KernelMeasure {
  double length_mm = not_measured();  // PARALLELPRINCIPALAXIS (§2.4, eq. 2.22)
  double width_mm = not_measured();   // extent along the minor axis
  double area_mm2 = not_measured();   // pixel area over the square of the scale
  cv::Point2d length_end0;            // the length line, image pixels
  cv::Point2d length_end1;
};

// Throws std::invalid_argument for a non-positive scale or an empty contour.
KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params);

}  // namespace rice
