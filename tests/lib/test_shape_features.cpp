#include "shape/shape_features.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>

#include "shape/contour_signature.h"
#include "shape/curvature_histogram.h"

using namespace rice;

namespace {
const std::vector<cv::Point2d> kKite = {{3, 0}, {0, 1}, {-1, 0}, {0, -1}};
}

TEST(ShapeFeatures, NamesRoundTrip) {
  for (ShapeFeature f : {ShapeFeature::ccdc, ShapeFeature::vel, ShapeFeature::ch})
    EXPECT_EQ(shape_feature_from_string(to_string(f)), f);
  EXPECT_EQ(shape_feature_from_string("CCDC"), ShapeFeature::ccdc);
  EXPECT_THROW(shape_feature_from_string("sha"), std::invalid_argument);
}

TEST(ShapeFeatures, EachFeatureIsTheOneItNames) {
  const auto ccdc = compute_shape_feature(kKite, {ShapeFeature::ccdc, 16});
  EXPECT_EQ(ccdc, centroid_contour_distance(kKite, 16));
  EXPECT_EQ(compute_shape_feature(kKite, {ShapeFeature::vel, 16}), contour_velocity(ccdc));
  CurvatureHistogramParams p;
  p.bins = 10;
  EXPECT_EQ(compute_shape_feature(kKite, {ShapeFeature::ch, 10}), curvature_histogram(kKite, p));
  const auto vel = compute_shape_feature(kKite, {ShapeFeature::vel, 16});
  EXPECT_NEAR(std::accumulate(vel.begin(), vel.end(), 0.0), 0.0, 1e-15);
  EXPECT_THROW(compute_shape_feature(kKite, {ShapeFeature::ccdc, 1}), std::invalid_argument);
}
