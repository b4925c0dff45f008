#include "background_level.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace rice {

double background_level(const cv::Mat& gray, int step) {
  if (gray.empty() || (gray.type() != CV_8UC1 && gray.type() != CV_16UC1))
    throw std::invalid_argument("background_level: the frame must be a non-empty CV_8UC1 or CV_16UC1 image");
  if (step < 1) throw std::invalid_argument("background_level: step must be >= 1");
  std::vector<int> levels;
  levels.reserve(static_cast<size_t>((gray.rows / step + 1) * (gray.cols / step + 1)));
  const bool wide = gray.type() == CV_16UC1;
  for (int y = 0; y < gray.rows; y += step)
    for (int x = 0; x < gray.cols; x += step) levels.push_back(wide ? gray.at<uint16_t>(y, x) : gray.at<uint8_t>(y, x));
  const auto middle = levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 2);
  std::nth_element(levels.begin(), middle, levels.end());
  return *middle;
}

}  // namespace rice
