#include "length/chords.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analytic_shapes.h"

using namespace rice;
using namespace rice_test_shapes;

TEST(Chords, LongestChordOfAHorizontalBarIsItsPixelCount) {
  const Contour bar{{3, 4}, {4, 4}, {5, 4}, {6, 4}, {7, 4}, {6, 4}, {5, 4}, {4, 4}};  // a 5-pixel bar traced
  const LengthMeasure m = longest_chord(bar);
  EXPECT_NEAR(m.length, 5.0, 1e-12);
  // The ends are the outer sides of the end pixels, in either order.
  EXPECT_NEAR(std::min(m.end0.x, m.end1.x), 2.5, 1e-12);
  EXPECT_NEAR(std::max(m.end0.x, m.end1.x), 7.5, 1e-12);
  EXPECT_NEAR(m.end0.y, 4.0, 1e-12);
}

TEST(Chords, CentroidChordOfASymmetricShapeIsTheLongestChord) {
  // An ellipse is centrally symmetric: its longest chord passes through the centre.
  const Contour c = outer_contour(ellipse_mask(cv::Size(100, 100), 50.0, 50.0, 30.0, 10.0, 25.0));
  EXPECT_NEAR(longest_centroid_chord(c, {50.0, 50.0}).length, longest_chord(c).length, 1e-9);
}

TEST(Chords, CentroidChordOfATriangleMissesTheLongestChord) {
  // Right triangle with legs 60 (x) and 30 (y): the longest chord is the
  // hypotenuse, 67.1, which misses the centroid (20, 10) from the right
  // angle by 60 * 30 / 67.1 / 3 = 8.9 px. The chords through the centroid are
  // at most the one from the far acute corner (60, 0) through the centroid to
  // the opposite leg: it meets x = 0 at y = 15, so |(60, -15)| = 61.8 long.
  cv::Mat m = cv::Mat::zeros(50, 80, CV_8UC1);
  const std::vector<cv::Point> corners{{10, 10}, {70, 10}, {10, 40}};
  cv::fillConvexPoly(m, corners, cv::Scalar(255));
  const Contour c = outer_contour(m);
  const double hypotenuse = std::hypot(60.0, 30.0);
  EXPECT_NEAR(longest_chord(c).length, hypotenuse + 90.0 / hypotenuse, 1e-9);
  const cv::Point2d centroid(10 + 20.0, 10 + 10.0);
  EXPECT_NEAR(longest_centroid_chord(c, centroid).length, std::hypot(60.0, 15.0) + 75.0 / std::hypot(60.0, 15.0),
              1.5);
}

TEST(Chords, EmptyContourThrows) {
  EXPECT_THROW(longest_chord(Contour{}), std::invalid_argument);
  EXPECT_THROW(longest_centroid_chord(Contour{}, {0, 0}), std::invalid_argument);
}
