#include "plane_outline.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "principal_axis.h"

namespace rice {

namespace {

// Pixel count and second central moments of the non-zero pixels of a mask,
// in the mask's coordinates. Integer sums per row (exact) then double;
// several times faster than cv::moments on kernel-sized masks.
struct PixelMoments {
  double count = 0.0;
  double mean_x = 0.0;
  double mean_y = 0.0;
  double mu20 = 0.0;
  double mu11 = 0.0;
  double mu02 = 0.0;
};

PixelMoments pixel_moments(const cv::Mat& mask) {
  int64_t n = 0, sum_x = 0, sum_y = 0, sum_xx = 0, sum_xy = 0, sum_yy = 0;
  const int width = mask.cols;
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* row = mask.ptr<uint8_t>(y);
    int64_t row_n = 0, row_x = 0, row_xx = 0;
    if (width <= 1024) {
      // 32-bit sums vectorise; x^2 summed over a row stays below 1024^3 / 3 < 2^31.
      int32_t n32 = 0, x32 = 0, xx32 = 0;
      for (int x = 0; x < width; ++x) {
        const bool inside = row[x] != 0;
        n32 += inside ? 1 : 0;
        x32 += inside ? x : 0;
        xx32 += inside ? x * x : 0;
      }
      row_n = n32;
      row_x = x32;
      row_xx = xx32;
    } else {
      for (int x = 0; x < width; ++x) {
        if (row[x] == 0) continue;
        ++row_n;
        row_x += x;
        row_xx += static_cast<int64_t>(x) * x;
      }
    }
    n += row_n;
    sum_x += row_x;
    sum_xx += row_xx;
    sum_y += row_n * y;
    sum_xy += row_x * y;
    sum_yy += row_n * y * y;
  }
  PixelMoments m;
  if (n == 0) return m;
  m.count = static_cast<double>(n);
  m.mean_x = sum_x / m.count;
  m.mean_y = sum_y / m.count;
  m.mu20 = sum_xx - m.mean_x * sum_x;
  m.mu11 = sum_xy - m.mean_x * sum_y;
  m.mu02 = sum_yy - m.mean_y * sum_y;
  return m;
}

// Area, centroid and central second moments per unit area of a closed
// polygon (Green's theorem), coordinates taken relative to its first vertex
// for precision.
// with_covariance false: the centroid alone (the same value; the second moments are not summed).
template <bool with_covariance>
void polygon_moments(const std::vector<cv::Point2d>& polygon, PlaneOutline& outline) {
  if (polygon.size() < 3) throw std::invalid_argument("edge_outline: needs at least 3 boundary points");
  const cv::Point2d o = polygon[0];
  double a = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d p = polygon[i] - o, q = polygon[i + 1 < n ? i + 1 : 0] - o;
    const double cross = p.x * q.y - q.x * p.y;
    a += cross;
    sx += (p.x + q.x) * cross;
    sy += (p.y + q.y) * cross;
    if (with_covariance) {
      sxx += (p.x * p.x + p.x * q.x + q.x * q.x) * cross;
      syy += (p.y * p.y + p.y * q.y + q.y * q.y) * cross;
      sxy += (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) * cross;
    }
  }
  a *= 0.5;
  if (!(std::abs(a) > 0.0)) throw std::invalid_argument("edge_outline: the boundary polygon has no area");
  const double mx = sx / (6 * a), my = sy / (6 * a);
  outline.centroid = o + cv::Point2d(mx, my);
  if (with_covariance) {
    const double cxx = sxx / (12 * a) - mx * mx, cyy = syy / (12 * a) - my * my, cxy = sxy / (24 * a) - mx * my;
    outline.covariance = cv::Matx22d(cxx, cxy, cxy, cyy);
  }
}

}  // namespace

const char* to_string(BoundaryModel model) {
  switch (model) {
    case BoundaryModel::pixel_squares: return "pixel-squares";
    case BoundaryModel::subpixel: return "subpixel";
  }
  return "unknown";
}

BoundaryModel parse_boundary_model(const std::string& name) {
  if (name == "pixel-squares") return BoundaryModel::pixel_squares;
  if (name == "subpixel") return BoundaryModel::subpixel;
  throw std::invalid_argument("unknown boundary model '" + name + "' (accepted: subpixel, pixel-squares)");
}

double PlaneOutline::cell_extent_along(cv::Point2d d) const {
  return std::abs(d.x * cell(0, 0) + d.y * cell(1, 0)) + std::abs(d.x * cell(0, 1) + d.y * cell(1, 1));
}

PlaneOutline pixel_square_points(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("pixel_square_outline: contour is empty");
  PlaneOutline outline;
  outline.points.assign(contour.begin(), contour.end());
  outline.cell = cv::Matx22d::eye();
  outline.centroid_tolerance = 0.5;
  return outline;
}

PlaneOutline pixel_square_outline(ContourView contour, const cv::Mat& region_mask, cv::Point region_origin) {
  if (contour.empty()) throw std::invalid_argument("pixel_square_outline: contour is empty");
  if (region_mask.empty() || region_mask.type() != CV_8UC1)
    throw std::invalid_argument("pixel_square_outline: region_mask must be a non-empty CV_8UC1 mask");
  const PixelMoments moments = pixel_moments(region_mask);
  if (moments.count <= 0.0)
    throw std::invalid_argument("pixel_square_outline: region_mask holds no pixel of the object");
  PlaneOutline outline = pixel_square_points(contour);
  outline.centroid = cv::Point2d(region_origin.x + moments.mean_x, region_origin.y + moments.mean_y);
  outline.centroid_px = outline.centroid;
  constexpr double kUnitSquareVariance = 1.0 / 12.0;
  outline.covariance = cv::Matx22d(moments.mu20 / moments.count + kUnitSquareVariance, moments.mu11 / moments.count,
                                   moments.mu11 / moments.count, moments.mu02 / moments.count + kUnitSquareVariance);
  return outline;
}

PlaneOutline pixel_square_outline(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("pixel_square_outline: contour is empty");
  cv::Point origin;
  const cv::Mat mask = fill_contour_region(contour, 0, &origin);
  return pixel_square_outline(contour, mask, origin);
}

PlaneOutline to_millimetres(const PlaneOutline& px, const Calibration& calibration) {
  PlaneOutline mm;
  const cv::Matx22d j = calibration.jacobian(px.centroid_px);
  if (!(std::abs(cv::determinant(j)) > 0.0))
    throw std::invalid_argument("to_millimetres: the calibration's Jacobian is singular at the kernel");
  mm.points.resize(px.points.size());
  for (size_t i = 0; i < px.points.size(); ++i) mm.points[i] = calibration.to_mm(px.points[i]);
  mm.cell = j * px.cell;
  mm.centroid = calibration.to_mm(px.centroid_px);
  mm.covariance = j * px.covariance * j.t();
  mm.centroid_tolerance = px.centroid_tolerance * std::sqrt(std::abs(cv::determinant(j)));
  mm.centroid_px = px.centroid_px;
  mm.px_per_unit = px.px_per_unit * j.inv();
  return mm;
}

PlaneOutline edge_outline(const std::vector<cv::Point2d>& edge_px) {
  PlaneOutline outline;
  outline.points = edge_px;
  polygon_moments<true>(outline.points, outline);
  outline.centroid_px = outline.centroid;
  outline.centroid_tolerance = 0.5;
  return outline;
}

PlaneOutline edge_outline(const std::vector<cv::Point2d>& edge_px, const Calibration& calibration) {
  PlaneOutline outline;
  calibration.to_mm(edge_px, outline.points);
  polygon_moments<true>(outline.points, outline);
  // The polygon's centroid in image pixels, for the Jacobian and the way back.
  PlaneOutline px;
  polygon_moments<false>(edge_px, px);  // its centroid is all that is used
  const cv::Matx22d j = calibration.jacobian(px.centroid);
  if (!(std::abs(cv::determinant(j)) > 0.0))
    throw std::invalid_argument("edge_outline: the calibration's Jacobian is singular at the kernel");
  outline.centroid_tolerance = 0.5 * std::sqrt(std::abs(cv::determinant(j)));
  // Map back around the mapped centroid: to_mm(px.centroid) is within second
  // order of the mapped polygon's centroid; use the pair that matches.
  outline.centroid_px = px.centroid + j.inv() * (outline.centroid - calibration.to_mm(px.centroid));
  outline.px_per_unit = j.inv();
  return outline;
}

}  // namespace rice
