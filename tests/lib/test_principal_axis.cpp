#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "analytic_shapes.h"
#include "length/principal_axis.h"
#include "core/math_constants.h"

namespace {

using rice::AxisMeasure;
using rice::Contour;
using rice::parallel_principal_axis;

using rice::kPi;
const double kSqrt2 = std::sqrt(2.0);

using rice_test_shapes::ellipse_mask;

// The outer contour of the largest object of a binary image.
Contour outer_contour(const cv::Mat& binary) {
  const Contour c = rice_test_shapes::outer_contour(binary);
  EXPECT_FALSE(c.empty());
  return c;
}

// Difference of two axis angles, modulo pi, in [0, pi/2].
double axis_angle_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

TEST(ParallelPrincipalAxis, WideRectangleLengthIsItsWidthInPixels) {
  cv::Mat binary = cv::Mat::zeros(60, 80, CV_8UC1);
  cv::rectangle(binary, cv::Rect(10, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.length, 30.0, 1e-9);
  EXPECT_NEAR(m.width, 10.0, 1e-9);
  EXPECT_NEAR(m.angle_rad, 0.0, 1e-12);
  EXPECT_NEAR(m.centroid.x, 24.5, 1e-9);
  EXPECT_NEAR(m.centroid.y, 24.5, 1e-9);
  // The length line spans the pixel squares: x from 9.5 to 39.5 through the centroid.
  EXPECT_NEAR(m.length_end0.x, 9.5, 1e-9);
  EXPECT_NEAR(m.length_end0.y, 24.5, 1e-9);
  EXPECT_NEAR(m.length_end1.x, 39.5, 1e-9);
  EXPECT_NEAR(m.length_end1.y, 24.5, 1e-9);
}

TEST(ParallelPrincipalAxis, TallRectangleLengthIsItsHeightInPixels) {
  cv::Mat binary = cv::Mat::zeros(60, 80, CV_8UC1);
  cv::rectangle(binary, cv::Rect(10, 5, 7, 41), cv::Scalar(255), cv::FILLED);
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.length, 41.0, 1e-9);
  EXPECT_NEAR(m.width, 7.0, 1e-9);
  EXPECT_NEAR(axis_angle_difference(m.angle_rad, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(cv::norm(m.length_end1 - m.length_end0), 41.0, 1e-9);
}

TEST(ParallelPrincipalAxis, SquareIsAsLongAsItIsWide) {
  cv::Mat binary = cv::Mat::zeros(40, 40, CV_8UC1);
  cv::rectangle(binary, cv::Rect(5, 5, 12, 12), cv::Scalar(255), cv::FILLED);
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.length, 12.0, 1e-9);
  EXPECT_NEAR(m.width, 12.0, 1e-9);
}

TEST(ParallelPrincipalAxis, SinglePixelIsOneByOne) {
  const Contour pixel = {{7, 3}};
  const AxisMeasure m = parallel_principal_axis(pixel);
  EXPECT_DOUBLE_EQ(m.length, 1.0);
  EXPECT_DOUBLE_EQ(m.width, 1.0);
  EXPECT_DOUBLE_EQ(m.angle_rad, 0.0);
  EXPECT_DOUBLE_EQ(m.centroid.x, 7.0);
  EXPECT_DOUBLE_EQ(m.centroid.y, 3.0);
}

TEST(ParallelPrincipalAxis, HorizontalLineOfNPixelsIsNLong) {
  cv::Mat binary = cv::Mat::zeros(20, 40, CV_8UC1);
  cv::line(binary, {5, 10}, {29, 10}, cv::Scalar(255));
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.length, 25.0, 1e-9);
  EXPECT_NEAR(m.width, 1.0, 1e-9);
  EXPECT_NEAR(m.angle_rad, 0.0, 1e-12);
}

TEST(ParallelPrincipalAxis, DiagonalLineOfNPixelsIsNSqrt2Long) {
  // n pixels on the diagonal: centres span (n - 1) sqrt 2 along it, and one
  // pixel square adds its diagonal, sqrt 2: n sqrt 2. Across: one diagonal.
  for (int n : {2, 5, 17}) {
    Contour line;
    for (int i = 0; i < n; ++i) line.push_back({3 + i, 4 + i});
    for (int i = n - 2; i > 0; --i) line.push_back({3 + i, 4 + i});  // traced back, as findContours does
    const AxisMeasure m = parallel_principal_axis(line);
    EXPECT_NEAR(m.length, n * kSqrt2, 1e-9) << n;
    EXPECT_NEAR(m.width, kSqrt2, 1e-9) << n;
    EXPECT_NEAR(m.angle_rad, kPi / 4, 1e-9) << n;
    EXPECT_NEAR(m.centroid.x, 3 + (n - 1) / 2.0, 1e-9) << n;
  }
}

TEST(ParallelPrincipalAxis, AntiDiagonalLineHasNegativeAngle) {
  cv::Mat binary = cv::Mat::zeros(30, 30, CV_8UC1);
  cv::line(binary, {5, 20}, {15, 10}, cv::Scalar(255));  // 11 pixels, up and right
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.length, 11 * kSqrt2, 1e-9);
  EXPECT_NEAR(m.angle_rad, -kPi / 4, 1e-9);
}

TEST(ParallelPrincipalAxis, OnePixelBumpDoesNotTiltAThinBar) {
  // A 20x1 bar with one pixel above its middle. The contour polygon's only area
  // is the bump's small triangle, so polygon moments would give the triangle's
  // axis; the region's pixel moments give mu11 = -0.48 against mu20 = 665:
  // phi = atan2(-0.95, 665) / 2, about -0.0007 rad.
  cv::Mat binary = cv::Mat::zeros(20, 40, CV_8UC1);
  cv::line(binary, {5, 10}, {24, 10}, cv::Scalar(255));
  binary.at<uint8_t>(9, 15) = 255;
  const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
  EXPECT_NEAR(m.angle_rad, 0.0, 0.002);
  EXPECT_NEAR(m.length, 20.0, 0.05);
}

TEST(ParallelPrincipalAxis, RasterisedEllipseLengthIsTwiceTheSemiMajorAxis) {
  // A kernel of 6.6 x 2 mm at 12 px/mm: a = 39.6, b = 12 px. The pixel
  // centres inside the ellipse project within +-a on its axis, and the
  // lattice has centres close to both ends, so the centres' extent is 2a less
  // a fraction of a pixel; the measure adds one pixel square's extent along
  // the axis, ext = |cos| + |sin| (1 at 0 and 90 degrees, 1.41 at 45). So
  // 2a + ext - 1.5 <= length <= 2a + ext, i.e. 2a within about 1 px; the same
  // across with b.
  const double a = 39.6;
  const double b = 12.0;
  for (double angle : {0.0, 30.0, 45.0, 90.0, 120.0, 163.0}) {
    const cv::Mat binary = ellipse_mask({160, 160}, 80.3, 79.6, a, b, angle);
    const AxisMeasure m = parallel_principal_axis(outer_contour(binary));
    const double ext = std::abs(std::cos(angle * kPi / 180.0)) + std::abs(std::sin(angle * kPi / 180.0));
    EXPECT_LE(m.length, 2 * a + ext + 1e-9) << angle;
    EXPECT_GE(m.length, 2 * a + ext - 1.5) << angle;
    EXPECT_NEAR(m.length, 2 * a, 1.1) << angle;
    EXPECT_LE(m.width, 2 * b + ext + 1e-9) << angle;
    EXPECT_GE(m.width, 2 * b + ext - 1.5) << angle;
    EXPECT_LT(axis_angle_difference(m.angle_rad, angle * kPi / 180.0), 0.5 * kPi / 180.0) << angle;
    EXPECT_NEAR(m.centroid.x, 80.3, 0.1) << angle;
    EXPECT_NEAR(m.centroid.y, 79.6, 0.1) << angle;
    EXPECT_NEAR(cv::norm(m.length_end1 - m.length_end0), m.length, 1e-9) << angle;
    const cv::Point2d middle = 0.5 * (m.length_end0 + m.length_end1);
    EXPECT_NEAR(cv::norm(middle - cv::Point2d(80.3, 79.6)), 0.0, 1.0) << angle;
  }
}

TEST(ParallelPrincipalAxis, HolesDoNotChangeTheMeasure) {
  cv::Mat solid = cv::Mat::zeros(60, 80, CV_8UC1);
  cv::rectangle(solid, cv::Rect(10, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  cv::Mat ring = solid.clone();
  ring(cv::Rect(20, 23, 5, 4)).setTo(0);  // off-centre hole
  const AxisMeasure a = parallel_principal_axis(outer_contour(solid));
  const AxisMeasure b = parallel_principal_axis(outer_contour(ring));
  EXPECT_DOUBLE_EQ(a.length, b.length);
  EXPECT_DOUBLE_EQ(a.centroid.x, b.centroid.x);
}

TEST(ParallelPrincipalAxis, PrecomputedRegionGivesTheSameMeasure) {
  const cv::Mat binary = ellipse_mask({160, 160}, 80.3, 79.6, 39.6, 12.0, 30.0);
  const Contour contour = outer_contour(binary);
  cv::Point origin;
  const cv::Mat region = rice::fill_contour_region(contour, 4, &origin);
  const AxisMeasure direct = parallel_principal_axis(contour);
  const AxisMeasure from_region = parallel_principal_axis(contour, region, origin);
  EXPECT_DOUBLE_EQ(direct.length, from_region.length);
  EXPECT_DOUBLE_EQ(direct.width, from_region.width);
  EXPECT_DOUBLE_EQ(direct.angle_rad, from_region.angle_rad);
  EXPECT_NEAR(direct.centroid.x, from_region.centroid.x, 1e-9);
}

TEST(FillContourRegion, ReproducesTheObjectInAPaddedBox) {
  cv::Mat binary = cv::Mat::zeros(60, 80, CV_8UC1);
  cv::rectangle(binary, cv::Rect(10, 20, 30, 10), cv::Scalar(255), cv::FILLED);
  binary(cv::Rect(15, 22, 3, 3)).setTo(0);  // a hole, filled in the region
  cv::Point origin;
  const cv::Mat region = rice::fill_contour_region(outer_contour(binary), 3, &origin);
  EXPECT_EQ(origin, cv::Point(7, 17));
  EXPECT_EQ(region.size(), cv::Size(36, 16));
  EXPECT_EQ(cv::countNonZero(region), 300);
  EXPECT_EQ(cv::countNonZero(region(cv::Rect(3, 3, 30, 10)) != 255), 0);
}

TEST(FillContourRegion, RandomPatternsGiveTheComponentWithHolesFilled) {
  // Independent truth: holes are the background not 4-connected to the
  // outside; fill them, label 8-connected components, and compare each
  // object's region with its traced outer contour filled. Random patterns
  // are full of one-pixel-thin parts, diagonal joints and nested holes.
  // CHAIN_APPROX_SIMPLE contours (vertices only) take the drawContours path.
  cv::RNG rng(7);
  int objects = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int width = 2 + rng.uniform(0, 50);
    const int height = 2 + rng.uniform(0, 40);
    cv::Mat noise(height, width, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    const cv::Mat binary = noise < static_cast<int>(rng.uniform(0.25, 0.75) * 256);
    cv::Mat padded;
    cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(), cv::Scalar(), 4);
    const cv::Mat filled = (padded != 128)(cv::Rect(1, 1, width, height));
    cv::Mat labels;
    cv::connectedComponents(filled, labels, 8, CV_32S);
    for (int mode : {cv::CHAIN_APPROX_NONE, cv::CHAIN_APPROX_SIMPLE}) {
      std::vector<Contour> contours;
      cv::findContours(binary, contours, cv::RETR_EXTERNAL, mode);
      for (const Contour& contour : contours) {
        cv::Point origin;
        const int padding = trial % 4;
        const cv::Mat region = rice::fill_contour_region(contour, padding, &origin);
        const cv::Mat truth = labels == labels.at<int>(contour.front());
        cv::Mat region_in_image = cv::Mat::zeros(height + 2 * padding, width + 2 * padding, CV_8UC1);
        region.copyTo(region_in_image(cv::Rect(origin.x + padding, origin.y + padding, region.cols, region.rows)));
        cv::Mat truth_padded;
        cv::copyMakeBorder(truth, truth_padded, padding, padding, padding, padding, cv::BORDER_CONSTANT, 0);
        ASSERT_EQ(cv::countNonZero(region_in_image != truth_padded), 0)
            << "trial " << trial << (mode == cv::CHAIN_APPROX_NONE ? " pixel trace" : " vertices");
        ++objects;
      }
    }
  }
  EXPECT_GT(objects, 4000);
}

TEST(ParallelPrincipalAxis, RejectsAnEmptyContour) {
  EXPECT_THROW(parallel_principal_axis(Contour{}), std::invalid_argument);
  cv::Point origin;
  EXPECT_THROW(rice::fill_contour_region(Contour{}, 0, &origin), std::invalid_argument);
  EXPECT_THROW(rice::fill_contour_region(Contour{{1, 1}}, -1, &origin), std::invalid_argument);
}

}  // namespace

TEST(ParallelPrincipalAxis, InertiaLengthOfABlockIsTwoLengthsOverRootThree) {
  // PRINCIPALAXIS: variance of the 40 x 8 pixel squares along x is 40^2 / 12,
  // so the ellipse of inertia is 4 sqrt(40^2 / 12) = 80 / sqrt 3 long.
  cv::Mat binary = cv::Mat::zeros(30, 60, CV_8UC1);
  cv::rectangle(binary, cv::Rect(10, 10, 40, 8), cv::Scalar(255), cv::FILLED);
  EXPECT_NEAR(parallel_principal_axis(outer_contour(binary)).inertia_length, 80.0 / std::sqrt(3.0), 1e-9);
}

TEST(ParallelPrincipalAxis, InertiaLengthOfAnEllipseIsItsMajorAxis) {
  // Continuum: 2a exactly; the rasterisation adds up to about a pixel.
  const cv::Mat mask = ellipse_mask(cv::Size(120, 120), 60.3, 59.6, 40.0, 12.0, 35.0);
  EXPECT_NEAR(parallel_principal_axis(outer_contour(mask)).inertia_length, 80.0, 1.0);
}
