#include "local_threshold.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rice {

namespace {

void validate_frame(const cv::Mat& gray, const char* function) {
  if (gray.empty()) throw std::invalid_argument(std::string(function) + ": gray is empty");
  if (gray.type() != CV_8UC1 && gray.type() != CV_32FC1) {
    throw std::invalid_argument(std::string(function) +
                                ": gray must be one channel of 8-bit (CV_8UC1) or real (CV_32FC1) grey levels");
  }
}

// Niblack's rule row by row, for 8-bit or real grey levels.
template <typename Pixel>
void niblack_rows(const cv::Mat& gray, const cv::Mat& mean, const cv::Mat& deviation, float k, cv::Mat& binary) {
  for (int y = 0; y < gray.rows; ++y) {
    const Pixel* g = gray.ptr<Pixel>(y);
    const float* m = mean.ptr<float>(y);
    const float* d = deviation.ptr<float>(y);
    uint8_t* out = binary.ptr<uint8_t>(y);
    // eq. 2.17 on the negative: 255 - g < (255 - mu) + k sigma  <=>  g > mu - k sigma.
    for (int x = 0; x < gray.cols; ++x) out[x] = static_cast<float>(g[x]) > m[x] - k * d[x] ? 255 : 0;
  }
}

// Sauvola's rule row by row, for 8-bit or real grey levels.
template <typename Pixel>
void sauvola_rows(const cv::Mat& gray, const cv::Mat& mean, const cv::Mat& deviation, float k, float inv_range,
                  cv::Mat& binary) {
  for (int y = 0; y < gray.rows; ++y) {
    const Pixel* g = gray.ptr<Pixel>(y);
    const float* m = mean.ptr<float>(y);
    const float* d = deviation.ptr<float>(y);
    uint8_t* out = binary.ptr<uint8_t>(y);
    for (int x = 0; x < gray.cols; ++x) {
      const float negative_threshold = (255.0f - m[x]) * (1.0f + k * (d[x] * inv_range - 1.0f));
      out[x] = 255.0f - static_cast<float>(g[x]) < negative_threshold ? 255 : 0;
    }
  }
}

void validate_window(int window_px) {
  if (window_px < 1 || window_px % 2 == 0) {
    throw std::invalid_argument("LocalThresholdParams.window_px must be odd and >= 1, got " +
                                std::to_string(window_px));
  }
}

}  // namespace

void validate(const LocalThresholdParams& params) {
  validate_window(params.window_px);
  if (!std::isfinite(params.niblack_k)) {
    throw std::invalid_argument("LocalThresholdParams.niblack_k must be finite");
  }
  if (!std::isfinite(params.sauvola_k)) {
    throw std::invalid_argument("LocalThresholdParams.sauvola_k must be finite");
  }
  if (!std::isfinite(params.sauvola_range) || params.sauvola_range <= 0.0) {
    throw std::invalid_argument("LocalThresholdParams.sauvola_range must be > 0, got " +
                                std::to_string(params.sauvola_range));
  }
}

void local_mean_and_deviation(const cv::Mat& gray, int window_px, cv::Mat& mean, cv::Mat& deviation) {
  validate_frame(gray, "local_mean_and_deviation");
  validate_window(window_px);
  // Integral images in 64-bit floats: the sums of squares exceed 32 bits
  // (255^2 * N), and doubles hold them exactly up to 2^53.
  cv::Mat sum;
  cv::Mat square_sum;
  cv::integral(gray, sum, square_sum, CV_64F, CV_64F);
  const int rows = gray.rows;
  const int cols = gray.cols;
  const int half = window_px / 2;
  mean.create(gray.size(), CV_32F);
  deviation.create(gray.size(), CV_32F);
  std::vector<int> x0(cols);
  std::vector<int> x1(cols);
  for (int x = 0; x < cols; ++x) {
    x0[x] = std::max(0, x - half);
    x1[x] = std::min(cols, x + half + 1);
  }
  for (int y = 0; y < rows; ++y) {
    const int y0 = std::max(0, y - half);
    const int y1 = std::min(rows, y + half + 1);
    const double* s_top = sum.ptr<double>(y0);
    const double* s_bottom = sum.ptr<double>(y1);
    const double* q_top = square_sum.ptr<double>(y0);
    const double* q_bottom = square_sum.ptr<double>(y1);
    float* m_out = mean.ptr<float>(y);
    float* d_out = deviation.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const int a = x0[x];
      const int b = x1[x];
      const double count = static_cast<double>(y1 - y0) * (b - a);
      const double s = s_bottom[b] - s_bottom[a] - s_top[b] + s_top[a];
      const double q = q_bottom[b] - q_bottom[a] - q_top[b] + q_top[a];
      const double mu = s / count;
      const double variance = std::max(0.0, q / count - mu * mu);  // rounding can go just below 0
      m_out[x] = static_cast<float>(mu);
      d_out[x] = static_cast<float>(std::sqrt(variance));
    }
  }
}

void segment_niblack(const cv::Mat& gray, const LocalThresholdParams& params, cv::Mat& binary) {
  validate(params);
  cv::Mat mean;
  cv::Mat deviation;
  local_mean_and_deviation(gray, params.window_px, mean, deviation);
  binary.create(gray.size(), CV_8UC1);
  const float k = static_cast<float>(params.niblack_k);
  if (gray.depth() == CV_8U) {
    niblack_rows<uint8_t>(gray, mean, deviation, k, binary);
  } else {
    niblack_rows<float>(gray, mean, deviation, k, binary);
  }
}

void segment_sauvola(const cv::Mat& gray, const LocalThresholdParams& params, cv::Mat& binary) {
  validate(params);
  cv::Mat mean;
  cv::Mat deviation;
  local_mean_and_deviation(gray, params.window_px, mean, deviation);
  binary.create(gray.size(), CV_8UC1);
  const float k = static_cast<float>(params.sauvola_k);
  const float inv_range = static_cast<float>(1.0 / params.sauvola_range);
  if (gray.depth() == CV_8U) {
    sauvola_rows<uint8_t>(gray, mean, deviation, k, inv_range, binary);
  } else {
    sauvola_rows<float>(gray, mean, deviation, k, inv_range, binary);
  }
}

}  // namespace rice
