#include "signature_start.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rice {

std::vector<cv::Point2d> contour_in_mm(ContourView contour_px, double pixels_per_mm) {
  if (!(pixels_per_mm > 0.0) || !std::isfinite(pixels_per_mm))
    throw std::invalid_argument("contour_in_mm: pixels_per_mm must be a positive number");
  std::vector<cv::Point2d> mm;
  mm.reserve(contour_px.size);
  for (const cv::Point& p : contour_px) mm.emplace_back(p.x / pixels_per_mm, p.y / pixels_per_mm);
  return mm;
}

std::vector<cv::Point2d> contour_in_mm(ContourView contour_px, const Calibration& calibration) {
  std::vector<cv::Point2d> mm;
  mm.reserve(contour_px.size);
  for (const cv::Point& p : contour_px) mm.push_back(calibration.to_mm(cv::Point2d(p.x, p.y)));
  return mm;
}

namespace {

// Principal-axis angle from second central moments.
double axis_angle(double mu20, double mu11, double mu02) { return 0.5 * std::atan2(2.0 * mu11, mu20 - mu02); }

}  // namespace

OrientedContour orient_contour(const std::vector<cv::Point2d>& contour) {
  if (contour.size() < 3) throw std::invalid_argument("orient_contour: a contour needs at least 3 points");
  for (const auto& p : contour)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw std::invalid_argument("orient_contour: contour point is not finite");

  std::vector<cv::Point2d> pts = contour;
  // cv::contourArea takes 32-bit points; only the sign of the area is used.
  const std::vector<cv::Point2f> as_float(pts.begin(), pts.end());
  if (cv::contourArea(as_float, /*oriented=*/true) < 0.0) std::reverse(pts.begin(), pts.end());

  OrientedContour out;
  for (const auto& p : pts) out.centroid += p;
  out.centroid *= 1.0 / static_cast<double>(pts.size());

  // Polygon moments in double precision, about the centroid to avoid
  // cancellation far from the origin.
  std::vector<cv::Point2f> centred;
  centred.reserve(pts.size());
  for (const auto& p : pts) centred.emplace_back(static_cast<float>(p.x - out.centroid.x),
                                                 static_cast<float>(p.y - out.centroid.y));
  const cv::Moments m = cv::moments(centred, false);
  if (std::abs(m.m00) > 1e-12) {
    out.axis_angle_rad = axis_angle(m.mu20, m.mu11, m.mu02);
  } else {
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& p : pts) {
      const cv::Point2d d = p - out.centroid;
      sxx += d.x * d.x;
      sxy += d.x * d.y;
      syy += d.y * d.y;
    }
    out.axis_angle_rad = axis_angle(sxx, sxy, syy);
  }

  const cv::Point2d axis(std::cos(out.axis_angle_rad), std::sin(out.axis_angle_rad));
  size_t i_min = 0, i_max = 0;
  double proj_min = 0.0, proj_max = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double proj = (pts[i] - out.centroid).dot(axis);
    if (i == 0 || proj < proj_min) proj_min = proj, i_min = i;
    if (i == 0 || proj > proj_max) proj_max = proj, i_max = i;
  }
  const double d_min = cv::norm(pts[i_min] - out.centroid);
  const double d_max = cv::norm(pts[i_max] - out.centroid);
  const size_t start = d_min > d_max ? i_min : i_max;
  std::rotate(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(start), pts.end());

  out.arc_position.resize(pts.size());
  double s = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    out.arc_position[i] = s;
    s += cv::norm(pts[(i + 1) % pts.size()] - pts[i]);
  }
  out.perimeter = s;
  if (!(out.perimeter > 0.0)) throw std::invalid_argument("orient_contour: the contour has zero perimeter");
  out.points = std::move(pts);
  return out;
}

std::vector<cv::Point2d> resample_contour(const OrientedContour& c, int m) {
  if (m < 1) throw std::invalid_argument("resample_contour: at least one point is needed");
  const size_t count = c.points.size();
  std::vector<cv::Point2d> out(static_cast<size_t>(m));
  size_t seg = 0;  // from point seg to seg + 1; the last one closes the contour
  for (int i = 0; i < m; ++i) {
    const double t = c.perimeter * i / m;
    while (seg + 1 < count && c.arc_position[seg + 1] <= t) ++seg;
    const double s0 = c.arc_position[seg];
    const double s1 = seg + 1 < count ? c.arc_position[seg + 1] : c.perimeter;
    const double w = s1 > s0 ? (t - s0) / (s1 - s0) : 0.0;
    out[static_cast<size_t>(i)] = c.points[seg] + w * (c.points[(seg + 1) % count] - c.points[seg]);
  }
  return out;
}

}  // namespace rice
