#include "shape/signature_start.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(SignatureStart, ContourInMmDividesByTheScale) {
  const Contour px = {{12, 24}, {0, 6}};
  const auto mm = contour_in_mm(px, 12.0);
  EXPECT_DOUBLE_EQ(mm[0].x, 1.0);
  EXPECT_DOUBLE_EQ(mm[0].y, 2.0);
  EXPECT_DOUBLE_EQ(mm[1].y, 0.5);
  EXPECT_THROW(contour_in_mm(px, 0.0), std::invalid_argument);
}

// A model whose scale differs by axis and has an offset: each point goes through it, not through one scale.
class AffineModel : public PlaneModel {
 public:
  CalibrationMethod method() const override { return CalibrationMethod::prm; }
  cv::Point2d to_mm(cv::Point2d px) const override { return {px.x / 10.0, px.y / 20.0 + 1.0}; }
};

TEST(SignatureStart, ContourInMmGoesThroughTheCalibration) {
  const Contour px = {{12, 24}, {0, 6}};
  const Calibration calibration(std::make_shared<AffineModel>(), cv::Size(100, 100));
  const auto mm = contour_in_mm(px, calibration);
  ASSERT_EQ(mm.size(), 2u);
  EXPECT_DOUBLE_EQ(mm[0].x, 1.2);
  EXPECT_DOUBLE_EQ(mm[0].y, 2.2);
  EXPECT_DOUBLE_EQ(mm[1].x, 0.0);
  EXPECT_DOUBLE_EQ(mm[1].y, 1.3);
  // The uniform calibration is the plain scale.
  const auto uniform = contour_in_mm(px, Calibration::uniform(12.0));
  const auto scaled = contour_in_mm(px, 12.0);
  for (size_t i = 0; i < px.size(); ++i) {
    EXPECT_DOUBLE_EQ(uniform[i].x, scaled[i].x);
    EXPECT_DOUBLE_EQ(uniform[i].y, scaled[i].y);
  }
}

// A kite whose +x end (3, 0) is further from the vertex mean (0.5, 0) than
// its -x end (-1, 0): the signature starts there, whichever way and from
// whichever point the contour was traced.
TEST(SignatureStart, StartsAtTheAxisEndFurthestFromTheCentroid) {
  const std::vector<cv::Point2d> kite = {{0, 1}, {-1, 0}, {0, -1}, {3, 0}};
  for (bool reversed : {false, true}) {
    auto pts = kite;
    if (reversed) std::reverse(pts.begin(), pts.end());
    const OrientedContour c = orient_contour(pts);
    EXPECT_DOUBLE_EQ(c.points[0].x, 3.0);
    EXPECT_DOUBLE_EQ(c.points[0].y, 0.0);
    EXPECT_DOUBLE_EQ(c.centroid.x, 0.5);
    EXPECT_NEAR(c.axis_angle_rad, 0.0, 1e-9);
    // Counter-clockwise (positive shoelace area): after (3, 0) comes (0, 1).
    EXPECT_DOUBLE_EQ(c.points[1].x, 0.0);
    EXPECT_DOUBLE_EQ(c.points[1].y, 1.0);
    EXPECT_NEAR(c.perimeter, 2 * std::sqrt(2.0) + 2 * std::sqrt(10.0), 1e-12);
  }
}

TEST(SignatureStart, AxisFollowsTheLongSideOfARotatedRectangle) {
  const double a = 0.5;  // rad
  std::vector<cv::Point2d> r;
  for (auto p : {cv::Point2d(2, -1), cv::Point2d(2, 1), cv::Point2d(-2, 1), cv::Point2d(-2, -1)})
    r.emplace_back(std::cos(a) * p.x - std::sin(a) * p.y + 10, std::sin(a) * p.x + std::cos(a) * p.y - 3);
  EXPECT_NEAR(orient_contour(r).axis_angle_rad, a, 1e-6);
}

TEST(SignatureStart, ResamplesEvenlyByArcLength) {
  // Square of side 2 from (1, -1): 8 points, one every 1 mm.
  const OrientedContour c = orient_contour({{1, -1}, {1, 1}, {-1, 1}, {-1, -1}});
  const auto q = resample_contour(c, 8);
  ASSERT_EQ(q.size(), 8u);
  const cv::Point2d expected[] = {{1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}};
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(q[i].x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(q[i].y, expected[i].y, 1e-12) << i;
  }
}

TEST(SignatureStart, RefusesDegenerateContours) {
  EXPECT_THROW(orient_contour({{0, 0}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(orient_contour({{0, 0}, {0, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(orient_contour({{0, 0}, {NAN, 0}, {1, 0}}), std::invalid_argument);
}
