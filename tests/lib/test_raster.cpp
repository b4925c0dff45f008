#include "sim/raster.h"

#include <gtest/gtest.h>

namespace {

TEST(Raster, FillPolygonPaintsPixelCentresInside) {
  cv::Mat mask = cv::Mat::zeros(10, 10, CV_8UC1);
  // A 4 x 3 rectangle from (2, 1) to (6, 4): pixel centres 2.5..5.5
  // and 1.5..3.5.
  rice::sim::fill_polygon(mask, {{2, 1}, {6, 1}, {6, 4}, {2, 4}});
  EXPECT_EQ(cv::countNonZero(mask), 12);
  EXPECT_EQ(mask.at<uint8_t>(1, 2), 1);
  EXPECT_EQ(mask.at<uint8_t>(4, 6), 0);
}

TEST(Raster, CoverageSumsToThePolygonArea) {
  cv::Mat scratch;
  const std::vector<cv::Point2d> triangle{{1.3, 1.1}, {7.9, 2.2}, {3.1, 6.7}};
  const cv::Rect roi = rice::sim::pixel_bounds(triangle, 1);
  EXPECT_LE(roi.x, 0);
  EXPECT_GE(roi.x + roi.width, 9);
  const cv::Mat c = rice::sim::coverage_map(triangle, roi, 8, scratch);
  const double area =
      0.5 * std::abs((7.9 - 1.3) * (6.7 - 1.1) - (3.1 - 1.3) * (2.2 - 1.1));
  EXPECT_NEAR(cv::sum(c)[0], area, 0.02 * area);
}

} // namespace
