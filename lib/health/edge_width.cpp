#include "edge_width.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rice {

namespace {

// Bilinear grey level at (x, y), which lies in [0, cols - 1) x [0, rows - 1).
template <typename T>
double bilinear(const cv::Mat& gray, double x, double y) {
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const double fx = x - ix, fy = y - iy;
  const T* upper = gray.ptr<T>(iy);
  const T* lower = gray.ptr<T>(iy + 1);
  const double a = upper[ix] * (1.0 - fx) + upper[ix + 1] * fx;
  const double b = lower[ix] * (1.0 - fx) + lower[ix + 1] * fx;
  return a * (1.0 - fy) + b * fy;
}

// Where, going outwards from index `from`, the profile first falls below level (interpolated), in samples.
double first_fall_below(const std::vector<double>& profile, size_t from, double level) {
  for (size_t j = from + 1; j < profile.size(); ++j) {
    if (profile[j] >= level) continue;
    const double above = profile[j - 1], below = profile[j];
    return static_cast<double>(j - 1) + (above - level) / (above - below);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

template <typename T>
double width_of(const cv::Mat& gray, ContourView contour, const EdgeWidthParams& p) {
  const size_t n = contour.size;
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  long long twice_area = 0;  // orientation: which side of the travel is outside
  for (size_t i = 0; i < n; ++i) {
    const cv::Point& a = contour[i];
    const cv::Point& b = contour[(i + 1) % n];
    twice_area += static_cast<long long>(a.x) * b.y - static_cast<long long>(b.x) * a.y;
  }
  const double outward = twice_area >= 0 ? 1.0 : -1.0;
  const size_t k = std::min(static_cast<size_t>(p.tangent_half_window), (n - 1) / 2);
  const size_t count = static_cast<size_t>(std::floor((p.inside_px + p.outside_px) / p.sample_step_px)) + 1;
  const size_t centre = static_cast<size_t>(std::lround(p.inside_px / p.sample_step_px));
  std::vector<double> profile(count), widths;
  for (size_t i = 0; i < n; i += static_cast<size_t>(p.point_step)) {
    const cv::Point2d along = cv::Point2d(contour[(i + k) % n]) - cv::Point2d(contour[(i + n - k) % n]);
    const double length = std::hypot(along.x, along.y);
    if (length == 0.0) continue;
    const cv::Point2d normal(outward * along.y / length, -outward * along.x / length);
    const cv::Point2d first = cv::Point2d(contour[i]) - p.inside_px * normal;
    const cv::Point2d last = first + (static_cast<double>(count - 1) * p.sample_step_px) * normal;
    const auto in_frame = [&](const cv::Point2d& q) {
      return q.x >= 0.0 && q.y >= 0.0 && q.x < gray.cols - 1 && q.y < gray.rows - 1;
    };
    if (!in_frame(first) || !in_frame(last)) continue;
    for (size_t j = 0; j < count; ++j) {
      const cv::Point2d q = first + (static_cast<double>(j) * p.sample_step_px) * normal;
      profile[j] = bilinear<T>(gray, q.x, q.y);
    }
    // The rim: the profile's maximum up to one pixel beyond the boundary pixel centre.
    const size_t reach = std::min(count - 1, centre + static_cast<size_t>(std::lround(1.0 / p.sample_step_px)));
    const size_t top = static_cast<size_t>(std::max_element(profile.begin(), profile.begin() + reach + 1) - profile.begin());
    const double rim = profile[top];
    const double background = 0.5 * (profile[count - 1] + profile[count - 2]);
    if (!(rim > 0.0) || !(rim - background >= p.min_relative_contrast * rim)) continue;
    const double high = first_fall_below(profile, top, background + 0.9 * (rim - background));
    const double low = first_fall_below(profile, top, background + 0.1 * (rim - background));
    if (std::isfinite(high) && std::isfinite(low)) widths.push_back((low - high) * p.sample_step_px);
  }
  if (widths.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = widths.begin() + static_cast<std::ptrdiff_t>(widths.size() / 2);
  std::nth_element(widths.begin(), middle, widths.end());
  return *middle;
}

}  // namespace

double edge_width_px(const cv::Mat& gray, ContourView contour, const EdgeWidthParams& params) {
  if (gray.empty() || (gray.type() != CV_8UC1 && gray.type() != CV_16UC1))
    throw std::invalid_argument("edge_width_px: the frame must be a non-empty CV_8UC1 or CV_16UC1 image");
  if (params.point_step < 1 || params.tangent_half_window < 1 || !(params.inside_px >= 1.0) ||
      !(params.outside_px >= 1.0) || !(params.sample_step_px > 0.0 && params.sample_step_px <= 1.0) ||
      !(params.min_relative_contrast >= 0.0 && params.min_relative_contrast < 1.0))
    throw std::invalid_argument(
        "edge_width_px: point_step and tangent_half_window must be >= 1, inside_px and outside_px >= 1, "
        "sample_step_px in (0, 1], min_relative_contrast in [0, 1)");
  return gray.type() == CV_16UC1 ? width_of<uint16_t>(gray, contour, params) : width_of<uint8_t>(gray, contour, params);
}

}  // namespace rice
