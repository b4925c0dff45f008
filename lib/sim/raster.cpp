#include "raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rice::sim {

// Sets to 1 the pixels of mask whose centres lie inside polygon (even-odd
// rule); vertices in pixel units, pixel (u, v) covering [u, u+1) x [v, v+1).
// Unlike cv::fillPoly, which also paints the pixels the edges cross (about half
// a pixel outwards all round: +1.5 % area on a kernel at 4x supersampling),
// this is unbiased: the filled area converges to the polygon's as the pixels
// shrink.
void fill_polygon(cv::Mat& mask, const std::vector<cv::Point2d>& polygon) {
  std::vector<std::pair<int, double>> crossings;  // (row, x of the edge at the row centre)
  const size_t n = polygon.size();
  crossings.reserve(2 * static_cast<size_t>(mask.rows) + 16);
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d& a = polygon[i];
    const cv::Point2d& b = polygon[(i + 1) % n];
    if (a.y == b.y) continue;
    const double y_lo = std::min(a.y, b.y);
    const double y_hi = std::max(a.y, b.y);
    // Rows whose centre r + 0.5 lies in [y_lo, y_hi): half open, so a vertex
    // shared by two edges is counted once.
    const int r_begin = std::max(0, static_cast<int>(std::ceil(y_lo - 0.5)));
    const int r_end = std::min(mask.rows, static_cast<int>(std::ceil(y_hi - 0.5)));
    const double slope = (b.x - a.x) / (b.y - a.y);
    for (int r = r_begin; r < r_end; ++r) {
      crossings.emplace_back(r, a.x + (r + 0.5 - a.y) * slope);
    }
  }
  std::sort(crossings.begin(), crossings.end());
  size_t i = 0;
  while (i + 1 < crossings.size()) {
    const int row = crossings[i].first;
    if (crossings[i + 1].first != row) {  // an unpaired crossing: not for a closed polygon
      ++i;
      continue;
    }
    const int c_begin = std::max(0, static_cast<int>(std::ceil(crossings[i].second - 0.5)));
    const int c_end = std::min(mask.cols, static_cast<int>(std::ceil(crossings[i + 1].second - 0.5)));
    if (c_end > c_begin) {
      std::fill(mask.ptr<uint8_t>(row) + c_begin, mask.ptr<uint8_t>(row) + c_end, uint8_t{1});
    }
    i += 2;
  }
}

// Pixel bounds of a polygon in image pixels, with a margin of empty pixels.
cv::Rect pixel_bounds(const std::vector<cv::Point2d>& polygon, int margin) {
  double x_min = std::numeric_limits<double>::max();
  double y_min = x_min;
  double x_max = -x_min;
  double y_max = -x_min;
  for (const auto& p : polygon) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  }
  const int x0 = static_cast<int>(std::floor(x_min)) - margin;
  const int y0 = static_cast<int>(std::floor(y_min)) - margin;
  const int x1 = static_cast<int>(std::ceil(x_max)) + margin;
  const int y1 = static_cast<int>(std::ceil(y_max)) + margin;
  return {x0, y0, x1 - x0, y1 - y0};
}

// Share of each pixel of roi (CV_32F) inside the polygon (in image pixels):
// the polygon is rasterised at supersample x resolution into scratch and
// area-averaged down, so that edges quantise as on a real sensor. The average
// is the box sum cv::resize(INTER_AREA) makes at an integer factor, done here
// on the 0/1 bytes directly rather than on a float copy of the fine mask.
cv::Mat coverage_map(const std::vector<cv::Point2d>& polygon_px, const cv::Rect& roi, int supersample,
                     cv::Mat& scratch) {
  const int s = supersample;
  const int fine_rows = roi.height * s;
  const int fine_cols = roi.width * s;
  if (scratch.rows < fine_rows || scratch.cols < fine_cols) {
    scratch.create(std::max(scratch.rows, fine_rows), std::max(scratch.cols, fine_cols), CV_8UC1);
  }
  cv::Mat fine = scratch(cv::Rect(0, 0, fine_cols, fine_rows));
  fine.setTo(0);
  std::vector<cv::Point2d> scaled;
  scaled.reserve(polygon_px.size());
  for (const auto& p : polygon_px) {
    scaled.emplace_back((p.x - roi.x) * s, (p.y - roi.y) * s);
  }
  fill_polygon(fine, scaled);

  cv::Mat coverage(roi.size(), CV_32F);
  std::vector<int> counts(static_cast<size_t>(roi.width));
  const float per_fine_pixel = 1.0f / static_cast<float>(s * s);
  for (int r = 0; r < roi.height; ++r) {
    std::fill(counts.begin(), counts.end(), 0);
    for (int k = 0; k < s; ++k) {
      const uint8_t* row = fine.ptr<uint8_t>(r * s + k);
      for (int c = 0; c < roi.width; ++c) {
        int sum = 0;
        for (int j = 0; j < s; ++j) sum += row[c * s + j];
        counts[static_cast<size_t>(c)] += sum;
      }
    }
    float* out = coverage.ptr<float>(r);
    for (int c = 0; c < roi.width; ++c) out[c] = counts[static_cast<size_t>(c)] * per_fine_pixel;
  }
  return coverage;
}

}  // namespace rice::sim
