// Polygon rasterising shared by the simulator's renderers (chute frames,
// calibration target): unbiased fill at pixel centres and supersampled
// coverage. Pixel (u, v) covers [u, u+1) x [v, v+1) in these coordinates.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

// Sets to 1 the pixels of mask whose centres lie inside polygon (even-odd
// rule).
void fill_polygon(cv::Mat &mask, const std::vector<cv::Point2d> &polygon);
// Pixel bounds of a polygon, with a margin of empty pixels.
cv::Rect pixel_bounds(const std::vector<cv::Point2d> &polygon, int margin);
// Share of each pixel of roi (CV_32F) inside the polygon, rasterised at
// supersample x resolution into scratch and area-averaged down.
cv::Mat coverage_map(const std::vector<cv::Point2d> &polygon_px,
                     const cv::Rect &roi, int supersample, cv::Mat &scratch);

} // namespace rice::sim
