// A binary frame kept inside a one-pixel zero border, so that its object
// boundaries can be traced where it lies. OpenCV's tracer needs the border
// and cv::findContours copies the whole frame to add it; a segmenter that
// writes into frame() saves that copy (docs/performance.md).
#pragma once

#include <opencv2/core.hpp>

namespace rice {

class BorderedBinary {
 public:
  // The frame (CV_8UC1, size pixels), a view inside the bordered buffer; the
  // buffer is kept while the size stays. Write the binary image here (through
  // the reference: if it is assigned another image, traced() copies that in).
  // Throws std::invalid_argument for an empty size.
  cv::Mat& frame(cv::Size size);
  // The buffer with its border, the frame's pixels inside it, for a tracer
  // that may change them: it must leave zero pixels zero, the others
  // non-zero and the border zero. Throws std::logic_error before frame().
  cv::Mat& traced();

 private:
  cv::Mat bordered_, frame_;
};

}  // namespace rice
