#include "contact_placement.h"

#include <cmath>

namespace rice::sim {

namespace {

bool overlaps_at(const PlacedBody& a, const cv::Point& shift, const PlacedBody& b) {
  const cv::Rect moved = a.roi + shift;
  const cv::Rect common = moved & b.roi;
  if (common.empty()) return false;
  const cv::Mat in_a = a.mask(common - moved.tl()), in_b = b.mask(common - b.roi.tl());
  for (int y = 0; y < common.height; ++y) {
    const uchar* pa = in_a.ptr<uchar>(y);
    const uchar* pb = in_b.ptr<uchar>(y);
    for (int x = 0; x < common.width; ++x)
      if (pa[x] && pb[x]) return true;
  }
  return false;
}

// The first body of placed that a, shifted, overlaps; -1 for none.
int first_overlapped(const PlacedBody& a, const cv::Point& shift, const std::vector<PlacedBody>& placed) {
  for (size_t i = 0; i < placed.size(); ++i)
    if (overlaps_at(a, shift, placed[i])) return static_cast<int>(i);
  return -1;
}

}  // namespace

bool bodies_overlap(const PlacedBody& a, const PlacedBody& b) { return overlaps_at(a, cv::Point(0, 0), b); }

bool contact_shift(const PlacedBody& body, const std::vector<PlacedBody>& placed, double axis_angle_rad,
                   int max_shift_px, cv::Point* shift) {
  *shift = cv::Point(0, 0);
  const int hit = first_overlapped(body, *shift, placed);
  if (hit < 0) return true;
  cv::Point2d away = body.centre - placed[static_cast<size_t>(hit)].centre;
  double norm = std::hypot(away.x, away.y);
  if (norm < 1.0) {
    away = cv::Point2d(-std::sin(axis_angle_rad), std::cos(axis_angle_rad));
    norm = 1.0;
  }
  // Unit steps along the longer component: x and y change by at most one
  // pixel from one position to the next, so the first free position is
  // 8-connected to the body the position before overlapped.
  const double step = std::max(std::abs(away.x), std::abs(away.y)) / norm;
  const cv::Point2d unit = away / norm;
  for (int k = 1;; ++k) {
    const cv::Point2d offset = unit * (k / step);
    if (std::hypot(offset.x, offset.y) > max_shift_px) return false;
    const cv::Point free(static_cast<int>(std::lround(offset.x)), static_cast<int>(std::lround(offset.y)));
    if (first_overlapped(body, free, placed) < 0) return true;  // *shift: the position before
    *shift = free;
  }
}

}  // namespace rice::sim
