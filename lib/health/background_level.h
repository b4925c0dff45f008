// The background's grey level: the median of a grid of the frame's pixels.
// Kernels cover a few per cent of a frame (thesis §4.4: 4.2 % at 250 kg/h),
// so the median is a background pixel's level for any feed under half cover.
#pragma once

#include <opencv2/core.hpp>

namespace rice {

// Median of every step-th pixel of every step-th row of gray (CV_8UC1 or
// CV_16UC1). Throws std::invalid_argument for another type, an empty frame or
// step < 1.
double background_level(const cv::Mat& gray, int step = 4);

}  // namespace rice
