#include "shape_features.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "contour_signature.h"
#include "curvature_histogram.h"

namespace rice {

const char* to_string(ShapeFeature feature) {
  switch (feature) {
    case ShapeFeature::ccdc: return "ccdc";
    case ShapeFeature::vel: return "vel";
    case ShapeFeature::ch: return "ch";
  }
  return "?";
}

ShapeFeature shape_feature_from_string(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (ShapeFeature f : {ShapeFeature::ccdc, ShapeFeature::vel, ShapeFeature::ch})
    if (lower == to_string(f)) return f;
  throw std::invalid_argument("unknown shape feature '" + name + "' (expected ccdc, vel or ch)");
}

std::vector<double> compute_shape_feature(const std::vector<cv::Point2d>& contour_mm, const ShapeFeatureSpec& spec) {
  if (spec.size < 2) throw std::invalid_argument("shape feature size must be at least 2");
  switch (spec.feature) {
    case ShapeFeature::ccdc: return centroid_contour_distance(contour_mm, spec.size);
    case ShapeFeature::vel: return contour_velocity(centroid_contour_distance(contour_mm, spec.size));
    case ShapeFeature::ch: {
      CurvatureHistogramParams p;
      p.bins = spec.size;
      return curvature_histogram(contour_mm, p);
    }
  }
  throw std::invalid_argument("unknown shape feature");
}

}  // namespace rice
