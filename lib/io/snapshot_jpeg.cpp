#include "io/snapshot_jpeg.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rice {

std::vector<uint8_t> encode_snapshot_jpeg(const cv::Mat& image, ChannelOrder order, int quality) {
  if (image.empty()) throw std::invalid_argument("An empty frame cannot be a snapshot");
  cv::Mat eight_bit;
  switch (image.type()) {
    case CV_8UC1:
      eight_bit = image;
      break;
    case CV_16UC1: {
      double max_value = 0.0;
      cv::minMaxLoc(image, nullptr, &max_value);
      image.convertTo(eight_bit, CV_8U, max_value > 0 ? 255.0 / max_value : 1.0);
      break;
    }
    case CV_8UC3:
      if (order == ChannelOrder::rgb)
        cv::cvtColor(image, eight_bit, cv::COLOR_RGB2BGR);
      else
        eight_bit = image;
      break;
    case CV_8UC4:
      cv::cvtColor(image, eight_bit, order == ChannelOrder::rgb ? cv::COLOR_RGBA2BGR : cv::COLOR_BGRA2BGR);
      break;
    default:
      throw std::invalid_argument("A snapshot needs an 8-bit grey, 16-bit grey or 8-bit colour frame");
  }
  std::vector<uint8_t> jpeg;
  if (!cv::imencode(".jpg", eight_bit, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("JPEG encoding of the snapshot failed");
  return jpeg;
}

}  // namespace rice
