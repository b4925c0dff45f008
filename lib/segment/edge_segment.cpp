#include "edge_segment.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace rice {

namespace {

void validate_frame(const cv::Mat& gray, const char* function, bool real_levels_too = false) {
  if (gray.empty()) throw std::invalid_argument(std::string(function) + ": gray is empty");
  if (real_levels_too && gray.type() == CV_32FC1) return;
  if (gray.type() != CV_8UC1) {
    throw std::invalid_argument(std::string(function) + ": gray must be CV_8UC1 (8-bit, one channel)");
  }
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// Odd Gaussian size covering +-3 sigma (at least 3).
cv::Size gaussian_size(double sigma) {
  const int half = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  return cv::Size(2 * half + 1, 2 * half + 1);
}

}  // namespace

void validate(const EdgeParams& p) {
  require(std::isfinite(p.log_sigma) && p.log_sigma > 0.0 && p.log_sigma <= 100.0,
          "EdgeParams.log_sigma must be in (0, 100] px, got " + std::to_string(p.log_sigma));
  require(std::isfinite(p.log_threshold) && p.log_threshold >= 0.0,
          "EdgeParams.log_threshold must be >= 0, got " + std::to_string(p.log_threshold));
  require(std::isfinite(p.canny_sigma) && p.canny_sigma >= 0.0 && p.canny_sigma <= 100.0,
          "EdgeParams.canny_sigma must be in [0, 100] px, got " + std::to_string(p.canny_sigma));
  require(
      std::isfinite(p.canny_low) && std::isfinite(p.canny_high) && p.canny_low >= 0.0 && p.canny_low <= p.canny_high,
      "EdgeParams.canny_low and canny_high must satisfy 0 <= canny_low <= canny_high, got " +
          std::to_string(p.canny_low) + " and " + std::to_string(p.canny_high));
}

void fill_enclosed_background(cv::Mat& binary) {
  if (binary.empty() || binary.type() != CV_8UC1) {
    throw std::invalid_argument("fill_enclosed_background: binary must be a non-empty CV_8UC1 image");
  }
  // Flood the background from a one-pixel background frame around the image;
  // what the flood does not reach is enclosed.
  cv::Mat padded;
  cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  const cv::Mat inner = padded(cv::Rect(1, 1, binary.cols, binary.rows));
  cv::compare(inner, 128, binary, cv::CMP_NE);  // foreground or enclosed: 255
}

void segment_log(const cv::Mat& gray, const EdgeParams& params, cv::Mat& binary) {
  validate_frame(gray, "segment_log", true);
  validate(params);
  // Smoothed in floats: 8 bits would quantise L to whole grey levels.
  cv::Mat gray_float = gray;
  if (gray.depth() != CV_32F) gray.convertTo(gray_float, CV_32F);
  cv::Mat smoothed;
  cv::GaussianBlur(gray_float, smoothed, gaussian_size(params.log_sigma), params.log_sigma, params.log_sigma,
                   cv::BORDER_REPLICATE);
  cv::Mat laplacian;
  cv::Laplacian(smoothed, laplacian, CV_32F, 1, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::compare(laplacian, -params.log_threshold, binary, cv::CMP_LT);
  fill_enclosed_background(binary);
}

void segment_canny(const cv::Mat& gray, const EdgeParams& params, cv::Mat& binary) {
  validate_frame(gray, "segment_canny");
  validate(params);
  cv::Mat smoothed;
  if (params.canny_sigma > 0.0) {
    cv::GaussianBlur(gray, smoothed, gaussian_size(params.canny_sigma), params.canny_sigma, params.canny_sigma,
                     cv::BORDER_REPLICATE);
  } else {
    smoothed = gray;
  }
  cv::Mat edges;
  cv::Canny(smoothed, edges, params.canny_low, params.canny_high, 3, true);
  // The default border leaves pixels outside the frame out of the closing.
  cv::morphologyEx(edges, binary, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  fill_enclosed_background(binary);
}

}  // namespace rice
