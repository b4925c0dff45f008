// The seven length definitions on analytic shapes (thesis §2.4): exact values
// on pixel-aligned rectangles, and on rectangles and ellipses rasterised at
// several angles within the quantisation tolerance stated per test.
#include "length/length_measure.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analytic_shapes.h"

using namespace rice;
using namespace rice_test_shapes;

namespace {

double measure(const cv::Mat& mask, LengthDefinition d) { return measure_length(outer_contour(mask), d).length; }

// A pixel-aligned w x h block of pixels.
cv::Mat block(int w, int h) {
  cv::Mat m = cv::Mat::zeros(h + 20, w + 20, CV_8UC1);
  cv::rectangle(m, cv::Rect(10, 10, w, h), cv::Scalar(255), cv::FILLED);
  return m;
}

// Rasterising by pixel centres moves each end of an extent by at most one
// pixel's extent along it, |cos| + |sin| <= sqrt 2, and the added pixel extent
// takes back half of it on average: measured lengths lie within 1.5 px.
constexpr double kQuantisationPx = 1.5;

}  // namespace

TEST(LengthMeasure, AlignedBlockExactValues) {
  // 30 x 10 pixels: the union of the pixel squares is a 30 x 10 rectangle.
  const cv::Mat m = block(30, 10);
  EXPECT_NEAR(measure(m, LengthDefinition::parallel_principal_axis), 30.0, 1e-9);
  // Variance of the squares along x: 30^2 / 12, so 4 sqrt(75) = 2 * 30 / sqrt 3.
  EXPECT_NEAR(measure(m, LengthDefinition::principal_axis), 60.0 / std::sqrt(3.0), 1e-9);
  // Corner centres (29, 9) apart, grown by |cos| + |sin| = 38 / |(29, 9)|.
  const double centre_diagonal = std::hypot(29.0, 9.0);
  EXPECT_NEAR(measure(m, LengthDefinition::longest_chord), centre_diagonal + 38.0 / centre_diagonal, 1e-9);
  EXPECT_NEAR(measure(m, LengthDefinition::longest_centroid_chord), centre_diagonal + 38.0 / centre_diagonal, 1e-9);
  // Feret diameter of a 30 x 10 rectangle: its diagonal.
  EXPECT_NEAR(measure(m, LengthDefinition::rotating_calipers), std::hypot(30.0, 10.0), 1e-5);
  EXPECT_NEAR(measure(m, LengthDefinition::bounding_box), 30.0, 1e-9);
  EXPECT_NEAR(measure(m, LengthDefinition::minimum_bounding_box), 30.0, 1e-4);  // cv::minAreaRect works in float
}

TEST(LengthMeasure, SinglePixelIsOnePixelLongExceptForTheFits) {
  cv::Mat m = cv::Mat::zeros(5, 5, CV_8UC1);
  m.at<uint8_t>(2, 2) = 255;
  for (LengthDefinition d : {LengthDefinition::parallel_principal_axis, LengthDefinition::longest_chord,
                             LengthDefinition::longest_centroid_chord, LengthDefinition::bounding_box}) {
    EXPECT_NEAR(measure(m, d), 1.0, 1e-9) << to_string(d);
  }
  EXPECT_NEAR(measure(m, LengthDefinition::rotating_calipers), std::sqrt(2.0), 1e-6);  // the square's diagonal
  EXPECT_NEAR(measure(m, LengthDefinition::minimum_bounding_box), 1.0, 1e-5);
  EXPECT_NEAR(measure(m, LengthDefinition::principal_axis), 4.0 / std::sqrt(12.0), 1e-9);  // unit square's variance
}

class RotatedRectangle : public ::testing::TestWithParam<double> {};

TEST_P(RotatedRectangle, EachDefinitionWithinQuantisation) {
  const double angle = GetParam();
  const double length = 79.3, width = 24.6;  // a 6.6 x 2.05 mm box at 12 px/mm
  const cv::Mat m = rectangle_mask(cv::Size(140, 140), 70.3, 69.8, length, width, angle);
  const double c = std::abs(std::cos(angle * kPi / 180)), s = std::abs(std::sin(angle * kPi / 180));
  const double diagonal = std::hypot(length, width);
  EXPECT_NEAR(measure(m, LengthDefinition::parallel_principal_axis), length, kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::principal_axis), 2.0 * length / std::sqrt(3.0), kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::longest_chord), diagonal, kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::longest_centroid_chord), diagonal, kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::rotating_calipers), diagonal, kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::bounding_box), std::max(length * c + width * s, length * s + width * c),
              kQuantisationPx);
  EXPECT_NEAR(measure(m, LengthDefinition::minimum_bounding_box), length, kQuantisationPx);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedRectangle, ::testing::Values(0.0, 10.0, 30.0, 45.0, 60.0, 90.0, 135.0));

class RotatedEllipse : public ::testing::TestWithParam<double> {};

TEST_P(RotatedEllipse, EachDefinitionWithinQuantisation) {
  const double angle = GetParam();
  const double a = 39.6, b = 12.1;  // 6.6 x 2.0 mm at 12 px/mm
  const cv::Mat m = ellipse_mask(cv::Size(120, 120), 60.2, 59.7, a, b, angle);
  const double c = std::cos(angle * kPi / 180), s = std::sin(angle * kPi / 180);
  // Every definition but the bounding box is the major axis of an ellipse.
  for (LengthDefinition d : {LengthDefinition::parallel_principal_axis, LengthDefinition::principal_axis,
                             LengthDefinition::longest_chord, LengthDefinition::longest_centroid_chord,
                             LengthDefinition::rotating_calipers, LengthDefinition::minimum_bounding_box}) {
    EXPECT_NEAR(measure(m, d), 2.0 * a, kQuantisationPx) << to_string(d);
  }
  // The box around an ellipse: 2 sqrt(a^2 cos^2 + b^2 sin^2) wide, 2 sqrt(a^2 sin^2 + b^2 cos^2) high.
  const double box_w = 2 * std::sqrt(a * a * c * c + b * b * s * s);
  const double box_h = 2 * std::sqrt(a * a * s * s + b * b * c * c);
  EXPECT_NEAR(measure(m, LengthDefinition::bounding_box), std::max(box_w, box_h), kQuantisationPx);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedEllipse, ::testing::Values(0.0, 15.0, 30.0, 45.0, 72.0, 90.0, 160.0));

TEST(LengthMeasure, EndsSpanTheLength) {
  const cv::Mat m = rectangle_mask(cv::Size(140, 140), 70.3, 69.8, 79.3, 24.6, 30.0);
  for (LengthDefinition d : all_length_definitions()) {
    const LengthMeasure l = measure_length(outer_contour(m), d);
    EXPECT_NEAR(cv::norm(l.end1 - l.end0), l.length, 1e-4) << to_string(d);
  }
}

TEST(LengthMeasure, PixelExtent) {
  EXPECT_DOUBLE_EQ(pixel_extent_along({3.0, 0.0}), 1.0);
  EXPECT_NEAR(pixel_extent_along({1.0, -1.0}), std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(pixel_extent_along({0.0, 0.0}), 1.0);
}

TEST(LengthMeasure, EmptyContourThrows) {
  for (LengthDefinition d : all_length_definitions())
    EXPECT_THROW(measure_length(Contour{}, d), std::invalid_argument) << to_string(d);
}
