#include "kernel_brightness.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rice {

double kernel_brightness(const cv::Mat& gray, const cv::Rect& bbox, double area_px) {
  if (gray.type() != CV_8UC1 && gray.type() != CV_16UC1)
    throw std::invalid_argument("kernel_brightness: the frame must be CV_8UC1 or CV_16UC1");
  const cv::Rect box = bbox & cv::Rect(0, 0, gray.cols, gray.rows);
  if (box.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<int> levels;
  levels.reserve(static_cast<size_t>(box.area()));
  const bool wide = gray.type() == CV_16UC1;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) levels.push_back(wide ? gray.at<uint16_t>(y, x) : gray.at<uint8_t>(y, x));
  const double wanted = std::isfinite(area_px) ? std::round(area_px) : 1.0;
  const size_t n = static_cast<size_t>(std::clamp(wanted, 1.0, static_cast<double>(levels.size())));
  std::nth_element(levels.begin(), levels.begin() + static_cast<std::ptrdiff_t>(n - 1), levels.end(), std::greater<int>());
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) sum += levels[i];
  return sum / static_cast<double>(n);
}

}  // namespace rice
