#include "curvature_histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "signature_start.h"
#include "core/math_constants.h"

namespace rice {

namespace {
}  // namespace

std::vector<double> curvature_histogram(const std::vector<cv::Point2d>& contour_mm,
                                        const CurvatureHistogramParams& params) {
  if (params.bins < 1) throw std::invalid_argument("curvature_histogram: bins must be at least 1");
  if (params.samples_per_bin < 1)
    throw std::invalid_argument("curvature_histogram: samples_per_bin must be at least 1");
  if (!(params.max_turn_rad > 0.0 && params.max_turn_rad <= kPi))
    throw std::invalid_argument("curvature_histogram: max_turn_rad must be in (0, pi]");
  const int m = std::max(3, params.bins * params.samples_per_bin);
  const std::vector<cv::Point2d> q = resample_contour(orient_contour(contour_mm), m);

  std::vector<double> hist(static_cast<size_t>(params.bins), 0.0);
  const double bin_width = 2.0 * params.max_turn_rad / params.bins;
  for (int i = 0; i < m; ++i) {
    const cv::Point2d a = q[static_cast<size_t>(i)] - q[static_cast<size_t>((i + m - 1) % m)];
    const cv::Point2d b = q[static_cast<size_t>((i + 1) % m)] - q[static_cast<size_t>(i)];
    const double turn = std::atan2(a.x * b.y - a.y * b.x, a.dot(b));
    const int bin = static_cast<int>(std::floor((turn + params.max_turn_rad) / bin_width));
    hist[static_cast<size_t>(std::clamp(bin, 0, params.bins - 1))] += 1.0;
  }
  for (double& h : hist) h /= m;
  return hist;
}

}  // namespace rice
