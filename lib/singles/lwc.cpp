#include "lwc.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "../length/principal_axis.h"

namespace rice {

namespace {

void validate(const LwcParams& params) {
  if (!std::isfinite(params.max_length_mm) || params.max_length_mm <= 0.0) {
    throw std::invalid_argument("LwcParams.max_length_mm must be > 0, got " +
                                std::to_string(params.max_length_mm));
  }
  if (!std::isfinite(params.max_width_mm) || params.max_width_mm <= 0.0) {
    throw std::invalid_argument("LwcParams.max_width_mm must be > 0, got " +
                                std::to_string(params.max_width_mm));
  }
  if (!std::isfinite(params.corner_threshold) || params.corner_threshold < 0.0 ||
      params.corner_threshold > 1.0) {
    throw std::invalid_argument("LwcParams.corner_threshold must be a fraction in [0, 1], got " +
                                std::to_string(params.corner_threshold));
  }
  if (params.corner_window < 0 || (params.corner_window > 0 && params.corner_window % 2 == 0)) {
    throw std::invalid_argument("LwcParams.corner_window must be odd and >= 1, or 0 (by the scale), got " +
                                std::to_string(params.corner_window));
  }
}

}  // namespace

int corner_window_at(double pixels_per_mm) {
  if (!std::isfinite(pixels_per_mm) || pixels_per_mm <= 0.0)
    throw std::invalid_argument("corner_window_at: pixels_per_mm must be > 0, got " + std::to_string(pixels_per_mm));
  constexpr int kThesisWindow = 7;             // §4.2
  constexpr double kThesisPixelsPerMm = 12.0;  // the scale of the thesis's rig
  // The odd size nearest to the thesis's window in mm, capped where the
  // window would exceed any kernel (101 px: ricesingles' largest).
  const double size = std::min(kThesisWindow * pixels_per_mm / kThesisPixelsPerMm, 101.0);
  const int odd = 2 * static_cast<int>(std::lround((size - 1.0) / 2.0)) + 1;
  return std::max(kThesisWindow, odd);
}

LwcResult detect_single(ContourView contour, const LwcParams& params, double pixels_per_mm) {
  validate(params);
  if (!std::isfinite(pixels_per_mm) || pixels_per_mm <= 0.0)
    throw std::invalid_argument("detect_single: pixels_per_mm must be > 0, got " + std::to_string(pixels_per_mm));
  if (contour.empty()) throw std::invalid_argument("detect_single: contour is empty");

  const int window = params.corner_window > 0 ? params.corner_window : corner_window_at(pixels_per_mm);
  // The padding keeps every window centred on a perimeter pixel inside the mask.
  const int half_window = window / 2;
  cv::Point origin;
  cv::Mat region = fill_contour_region(contour, half_window, &origin);

  LwcResult result;
  // §4.2: a rough, uncalibrated PARALLELPRINCIPALAXIS length and width suffice here.
  const AxisMeasure axis = parallel_principal_axis(contour, region, origin);
  result.length_px = axis.length;
  result.width_px = axis.width;
  result.length_mm = result.length_px / pixels_per_mm;
  result.width_mm = result.width_px / pixels_per_mm;
  result.too_long = result.length_mm > params.max_length_mm;
  result.too_wide = result.width_mm > params.max_width_mm;

  // §4.2 corner test. Along a straight boundary the window centred on a
  // perimeter pixel is a little over half inside the object (its centre row
  // and the rows on the inner side: 4/7 for 7x7), and less at a convex bend,
  // so a single kernel, convex all round, stays near or below one half. Only
  // where the boundary turns inwards does the object wrap around the window:
  // at a concave notch of interior angle alpha about alpha/360 of it is
  // covered. Kernels are convex, so a notch that covers more than
  // corner_threshold is where two kernels meet. A pixel-exact right-angled
  // notch gives 37/49 = 0.755 at the traced notch pixels (the 8-connected
  // trace cuts the inner corner), just over the default 0.75: kernels meeting
  // at right angles are a marginal case, sharper junctions are clear.
  result.corner_window = window;
  const double window_area = static_cast<double>(window) * window;
  const int corner_limit = static_cast<int>(std::floor(params.corner_threshold * window_area));
  // A perimeter pixel may appear twice in the trace (one-pixel-thin parts);
  // count each pixel once. A visited pixel is marked 254 in the mask, after
  // the integral image is taken (the direct sums count 254 as inside).
  constexpr uint8_t kVisited = 254;
  // Window sums from the integral image of the mask (four reads per window;
  // the mask holds 255 inside, so the sums are 255 times the pixel counts,
  // exact in 32 bits below 8.4 Mpx). Larger masks sum the window directly.
  const bool use_integral = region.total() < static_cast<size_t>(INT32_MAX / 255);
  cv::Mat integral;
  if (use_integral) cv::integral(region, integral, CV_32S);
  for (const cv::Point& point : contour) {
    const int x = point.x - origin.x;
    const int y = point.y - origin.y;
    uint8_t& state = region.at<uint8_t>(y, x);
    if (state == kVisited) continue;
    state = kVisited;
    int covered = 0;
    if (use_integral) {
      const int x0 = x - half_window, y0 = y - half_window;
      const int32_t* top = integral.ptr<int32_t>(y0);
      const int32_t* bottom = integral.ptr<int32_t>(y0 + window);
      covered = (bottom[x0 + window] - bottom[x0] - top[x0 + window] + top[x0]) / 255;
    } else {
      for (int dy = 0; dy < window; ++dy) {
        const uint8_t* row = region.ptr<uint8_t>(y - half_window + dy) + (x - half_window);
        for (int dx = 0; dx < window; ++dx) covered += row[dx] >> 7;  // 255, 254 -> 1; 0 -> 0
      }
    }
    // covered / window_area > corner_threshold, in integers.
    if (covered > corner_limit) ++result.corner_count;
    result.max_corner_coverage = std::max(result.max_corner_coverage, covered / window_area);
  }

  result.single = !result.too_long && !result.too_wide && result.corner_count == 0;
  return result;
}

}  // namespace rice
