// How bright a kernel is: the mean grey level of its own pixels, taken as the
// area_px brightest pixels of its bounding box (a dark-field kernel is
// brighter than the background around it). Needs no threshold, so a dimmer
// light lowers it in proportion.
#pragma once

#include <opencv2/core.hpp>

namespace rice {

// gray: CV_8UC1 or CV_16UC1; bbox is clipped to the frame; area_px rounded,
// at least 1 and at most the clipped box. NaN for an empty box. Throws
// std::invalid_argument for another type.
double kernel_brightness(const cv::Mat& gray, const cv::Rect& bbox, double area_px);

}  // namespace rice
