// Sub-pixel iso-contours of a sampled field by marching squares: the smooth
// outline the simulator's real-kernel truth is measured on (kernel_photos.h),
// independent of the measuring chain's own edge finder (lib/length).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

// Closed polygons where field (CV_32F or CV_8U, one channel) crosses level,
// linearly interpolated between the samples. Sample (u, v) sits at the pixel
// centre (u + 0.5, v + 0.5), the convention of raster.h; samples beyond the
// field count as below level, so every contour closes. Saddle cells join the
// above-level samples when the cell's mean is above level. Holes come out as
// contours too. Ordered by decreasing enclosed area.
std::vector<std::vector<cv::Point2d>> iso_contours(const cv::Mat& field, double level);

// The iso-contour enclosing the largest area; empty when the field never
// reaches level.
std::vector<cv::Point2d> largest_iso_contour(const cv::Mat& field, double level);

}  // namespace rice::sim
