#include "length/plane_outline.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "affine_test_model.h"

using namespace rice;

namespace {

using rice_test::AffineModel;
using rice_test::rectangle_boundary;

}  // namespace

TEST(PlaneOutline, PixelSquaresOfARectangle) {
  // 30 x 10 pixels: centroid at the middle pixel position, variances
  // (w^2 - 1) / 12 + 1/12 = w^2 / 12: those of the continuous rectangle.
  const PlaneOutline o = pixel_square_outline(rectangle_boundary(10, 20, 30, 10));
  EXPECT_NEAR(o.centroid.x, 10 + 14.5, 1e-12);
  EXPECT_NEAR(o.centroid.y, 20 + 4.5, 1e-12);
  EXPECT_NEAR(o.covariance(0, 0), 30.0 * 30.0 / 12.0, 1e-9);
  EXPECT_NEAR(o.covariance(1, 1), 10.0 * 10.0 / 12.0, 1e-9);
  EXPECT_NEAR(o.covariance(0, 1), 0.0, 1e-9);
  EXPECT_EQ(o.cell, cv::Matx22d::eye());
  EXPECT_NEAR(o.cell_extent_along(cv::Point2d(std::sqrt(0.5), std::sqrt(0.5))), std::sqrt(2.0), 1e-12);
}

TEST(PlaneOutline, MillimetresThroughAnAffineMapping) {
  // A rotation by 30 degrees of an anisotropic scale (0.1, 0.05 mm per px):
  // the cell is the Jacobian, the covariance A S A^T, the centroid mapped.
  const double c = std::cos(CV_PI / 6), s = std::sin(CV_PI / 6);
  const cv::Matx22d a = cv::Matx22d(c, -s, s, c) * cv::Matx22d(0.1, 0, 0, 0.05);
  const Calibration calibration(std::make_shared<AffineModel>(a, cv::Point2d(3, -2)), cv::Size(200, 200));
  const PlaneOutline px = pixel_square_outline(rectangle_boundary(10, 20, 30, 10));
  const PlaneOutline mm = to_millimetres(px, calibration);
  ASSERT_EQ(mm.points.size(), px.points.size());
  const cv::Point2d expected_centroid = a * cv::Point2d(24.5, 24.5) + cv::Point2d(3, -2);
  EXPECT_NEAR(cv::norm(mm.centroid - expected_centroid), 0.0, 1e-12);
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(mm.cell(r, k), a(r, k), 1e-15);
  // Along the mapped long axis (R e_x) the variance is (30 x 0.1)^2 / 12.
  const cv::Vec2d along(c, s);
  EXPECT_NEAR((along.t() * mm.covariance * along)(0), 3.0 * 3.0 / 12.0, 1e-12);
  // Back to image pixels exactly (affine).
  EXPECT_NEAR(cv::norm(mm.to_image_px(calibration.to_mm(cv::Point2d(12.25, 7.5))) - cv::Point2d(12.25, 7.5)), 0.0,
              1e-9);
  EXPECT_NEAR(mm.centroid_tolerance, 0.5 * std::sqrt(0.1 * 0.05), 1e-15);
}

TEST(PlaneOutline, EdgePolygonMoments) {
  // A 6 x 2 rectangle with corner (1, 1), given clockwise in image
  // coordinates: area-weighted centroid (4, 2), variances 36/12 and 4/12.
  const std::vector<cv::Point2d> rectangle{{1, 1}, {7, 1}, {7, 3}, {1, 3}};
  const PlaneOutline o = edge_outline(rectangle);
  EXPECT_NEAR(o.centroid.x, 4.0, 1e-12);
  EXPECT_NEAR(o.centroid.y, 2.0, 1e-12);
  EXPECT_NEAR(o.covariance(0, 0), 3.0, 1e-12);
  EXPECT_NEAR(o.covariance(1, 1), 4.0 / 12.0, 1e-12);
  EXPECT_NEAR(o.covariance(0, 1), 0.0, 1e-12);
  EXPECT_EQ(o.cell, cv::Matx22d::zeros());
  // A right triangle (0,0), (3,0), (0,3): centroid (1, 1), covariance
  // xx = yy = 3^2 / 18, xy = -3^2 / 36.
  const PlaneOutline t = edge_outline(std::vector<cv::Point2d>{{0, 0}, {0, 3}, {3, 0}});
  EXPECT_NEAR(t.centroid.x, 1.0, 1e-12);
  EXPECT_NEAR(t.centroid.y, 1.0, 1e-12);
  EXPECT_NEAR(t.covariance(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(t.covariance(0, 1), -0.25, 1e-12);
}

TEST(PlaneOutline, BoundaryModelNames) {
  EXPECT_STREQ(to_string(BoundaryModel::subpixel), "subpixel");
  EXPECT_EQ(parse_boundary_model("pixel-squares"), BoundaryModel::pixel_squares);
  EXPECT_THROW(parse_boundary_model("crack"), std::invalid_argument);
}

TEST(PlaneOutline, RejectsBadInput) {
  EXPECT_THROW(pixel_square_outline(Contour{}), std::invalid_argument);
  EXPECT_THROW(edge_outline(std::vector<cv::Point2d>{{0, 0}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(edge_outline(std::vector<cv::Point2d>{{0, 0}, {1, 1}, {2, 2}}), std::invalid_argument);
}
