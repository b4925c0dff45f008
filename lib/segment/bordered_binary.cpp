#include "bordered_binary.h"

#include <stdexcept>

namespace rice {

cv::Mat& BorderedBinary::frame(cv::Size size) {
  if (size.width < 1 || size.height < 1) throw std::invalid_argument("BorderedBinary::frame: the size is empty");
  const cv::Size outer(size.width + 2, size.height + 2);
  if (bordered_.size() != outer || bordered_.type() != CV_8UC1) bordered_ = cv::Mat::zeros(outer, CV_8UC1);
  frame_ = bordered_(cv::Rect(1, 1, size.width, size.height));
  return frame_;
}

cv::Mat& BorderedBinary::traced() {
  if (bordered_.empty()) throw std::logic_error("BorderedBinary::traced: no frame() yet");
  const cv::Size inner(bordered_.cols - 2, bordered_.rows - 2);
  cv::Mat view = bordered_(cv::Rect(1, 1, inner.width, inner.height));
  if (frame_.data != view.data || frame_.size() != inner || frame_.type() != CV_8UC1 ||
      frame_.step[0] != view.step[0]) {
    // The frame was replaced by another image: its pixels into the border.
    if (frame_.size() != inner || frame_.type() != CV_8UC1)
      throw std::invalid_argument("BorderedBinary::traced: the frame is no longer a CV_8UC1 image of its size");
    frame_.copyTo(view);
    frame_ = view;
  }
  return bordered_;
}

}  // namespace rice
