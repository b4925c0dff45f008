// Shared by the real-kernel tests: the Koklu subset in tests/data/koklu and a
// synthetic photo of an ellipse of known size.
#pragma once

#include <cmath>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#ifndef RICE_TEST_DATA_DIR
#error "RICE_TEST_DATA_DIR must name tests/data"
#endif

inline std::string koklu_test_dir() { return std::string(RICE_TEST_DATA_DIR) + "/koklu"; }

// A grey photo (background 10, kernel 200) of an ellipse with semi-axes a_px,
// b_px, its major axis at angle_deg, centred at (cx, cy) in continuous pixel
// coordinates; edges anti-aliased by 8x8 supersampling.
inline cv::Mat ellipse_photo(double a_px, double b_px, double angle_deg, double cx = 125.3, double cy = 124.6,
                             int size = 250) {
  constexpr int s = 8;
  cv::Mat fine(size * s, size * s, CV_8UC1);
  const double t = angle_deg * 3.14159265358979323846 / 180.0;
  const double c = std::cos(t), sn = std::sin(t);
  for (int y = 0; y < fine.rows; ++y) {
    for (int x = 0; x < fine.cols; ++x) {
      const double px = (x + 0.5) / s - cx, py = (y + 0.5) / s - cy;
      const double u = c * px + sn * py, v = -sn * px + c * py;
      fine.at<uint8_t>(y, x) = (u * u) / (a_px * a_px) + (v * v) / (b_px * b_px) <= 1.0 ? 1 : 0;
    }
  }
  cv::Mat share;
  fine.convertTo(share, CV_32F);
  cv::resize(share, share, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  cv::Mat photo;
  share.convertTo(photo, CV_8U, 190.0, 10.0);
  return photo;
}
