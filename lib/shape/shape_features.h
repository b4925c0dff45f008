// The shape features of a kernel (§2.6.1, §5.2 Exp. 5.5): which ones, of what
// size, and computing them from a calibrated contour.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rice {

enum class ShapeFeature {
  ccdc,  // centroid contour distance curve, eq. 2.24-2.27
  vel,   // its first derivative (VEL)
  ch,    // curvature histogram (CH)
};

const char* to_string(ShapeFeature feature);
// "ccdc", "vel" or "ch" (any case); throws std::invalid_argument naming the
// accepted names otherwise.
ShapeFeature shape_feature_from_string(const std::string& name);

struct ShapeFeatureSpec {
  ShapeFeature feature = ShapeFeature::ccdc;
  int size = 16;  // §5.2 Exp. 5.5: each feature a 16-element vector
};

// The feature vector of one kernel, its contour in mm (contour_in_mm). CCDC
// and VEL with `size` elements, CH with `size` bins. Throws
// std::invalid_argument for size < 2 or a contour the features cannot use.
std::vector<double> compute_shape_feature(const std::vector<cv::Point2d>& contour_mm, const ShapeFeatureSpec& spec);

}  // namespace rice
