#include "lens_model.h"

#include <cmath>
#include <stdexcept>
#include "core/math_constants.h"

namespace rice::sim {

namespace {


bool finite(double v) { return std::isfinite(v); }

cv::Matx33d rotation_x(double rad) {
  const double c = std::cos(rad), s = std::sin(rad);
  return cv::Matx33d(1, 0, 0, 0, c, -s, 0, s, c);
}

cv::Matx33d rotation_y(double rad) {
  const double c = std::cos(rad), s = std::sin(rad);
  return cv::Matx33d(c, 0, s, 0, 1, 0, -s, 0, c);
}

}  // namespace

std::vector<std::string> lens_preset_names() { return {"none", "8mm", "16mm"}; }

LensParams lens_preset(const std::string& name, double pixels_per_mm) {
  LensParams p;
  p.preset = name;
  p.pixels_per_mm = pixels_per_mm;
  if (name == "none") return p;
  if (name == "8mm") {
    // 8 mm lens on 6.45 um pixels (a 1360x1024 ICX285-class sensor): f = 8 /
    // 0.00645 = 1240 px, so the image corner is at R = 0.69 in normalised
    // units. k1 was set so that the uncalibrated eps_sigma of 12 mm pairs at 12
    // px/mm comes out near Table 3.2's 249.6 um (docs/calibration.md gives the
    // figure); k2 > 0 as fitted barrel lenses usually show; tangential terms
    // and the tilt are small decentring and mounting errors, there so that a
    // purely radial model is not enough by construction.
    p.focal_px = 1240.0;
    p.k1 = -0.105;
    p.k2 = 0.01;
    p.p1 = 2e-4;
    p.p2 = -1e-4;
    p.tilt_x_deg = 0.3;
    p.tilt_y_deg = -0.2;
    p.principal_point_offset_px = {6.0, -4.0};
    return p;
  }
  if (name == "16mm") {
    p.focal_px = 2480.0;
    p.k1 = -0.135;
    p.p1 = 1e-4;
    p.tilt_x_deg = 0.2;
    p.principal_point_offset_px = {3.0, 2.0};
    return p;
  }
  std::string valid;
  for (const auto& n : lens_preset_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown lens preset \"" + name + "\" (valid: " + valid + ")");
}

LensModel::LensModel(const LensParams& params, cv::Size image_size) : params_(params), image_size_(image_size) {
  const LensParams& p = params_;
  if (image_size.width <= 0 || image_size.height <= 0)
    throw std::invalid_argument("LensModel: image size must be positive");
  if (!finite(p.pixels_per_mm) || p.pixels_per_mm <= 0)
    throw std::invalid_argument("LensParams.pixels_per_mm must be finite and > 0");
  if (!finite(p.focal_px) || p.focal_px < 0) throw std::invalid_argument("LensParams.focal_px must be finite and >= 0");
  for (double v : {p.k1, p.k2, p.k3, p.p1, p.p2, p.principal_point_offset_px.x, p.principal_point_offset_px.y})
    if (!finite(v)) throw std::invalid_argument("LensParams: distortion coefficients must be finite");
  if (!finite(p.tilt_x_deg) || !finite(p.tilt_y_deg) || std::abs(p.tilt_x_deg) >= 30 || std::abs(p.tilt_y_deg) >= 30)
    throw std::invalid_argument("LensParams.tilt_x_deg and tilt_y_deg must be in (-30, 30) degrees");
  principal_point_ =
      cv::Point2d(0.5 * (image_size.width - 1), 0.5 * (image_size.height - 1)) + p.principal_point_offset_px;
  identity_ = p.focal_px == 0.0;
  if (identity_ &&
      (p.k1 != 0 || p.k2 != 0 || p.k3 != 0 || p.p1 != 0 || p.p2 != 0 || p.tilt_x_deg != 0 || p.tilt_y_deg != 0))
    throw std::invalid_argument("LensParams: distortion and tilt need focal_px > 0");
  distance_mm_ = identity_ ? 0.0 : p.focal_px / p.pixels_per_mm;
  rotation_ = rotation_y(p.tilt_y_deg * kPi / 180.0) * rotation_x(p.tilt_x_deg * kPi / 180.0);
}

cv::Point2d LensModel::distort(cv::Point2d n) const {
  const LensParams& p = params_;
  const double x = n.x, y = n.y;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (p.k1 + r2 * (p.k2 + r2 * p.k3));
  return {x * radial + 2 * p.p1 * x * y + p.p2 * (r2 + 2 * x * x),
          y * radial + p.p1 * (r2 + 2 * y * y) + 2 * p.p2 * x * y};
}

cv::Point2d LensModel::to_px(cv::Point2d mm) const {
  if (identity_) return principal_point_ + mm * params_.pixels_per_mm;
  const cv::Vec3d c = rotation_ * cv::Vec3d(mm.x, mm.y, 0.0) + cv::Vec3d(0, 0, distance_mm_);
  const cv::Point2d d = distort({c[0] / c[2], c[1] / c[2]});
  return principal_point_ + d * params_.focal_px;
}

cv::Point2d LensModel::to_mm(cv::Point2d px) const {
  if (identity_) return (px - principal_point_) * (1.0 / params_.pixels_per_mm);
  const cv::Point2d target = (px - principal_point_) * (1.0 / params_.focal_px);
  // Newton on distort(n) = target, numerical Jacobian (the distortion is smooth
  // and mild enough to be monotonic over the field: no fish-eye, §3.1.1).
  cv::Point2d n = target;
  for (int it = 0; it < 50; ++it) {
    const cv::Point2d f = distort(n) - target;
    const double h = 1e-7;
    const cv::Point2d fx = (distort(n + cv::Point2d(h, 0)) - distort(n - cv::Point2d(h, 0))) / (2 * h);
    const cv::Point2d fy = (distort(n + cv::Point2d(0, h)) - distort(n - cv::Point2d(0, h))) / (2 * h);
    const double det = fx.x * fy.y - fy.x * fx.y;
    const cv::Point2d step((fy.y * f.x - fy.x * f.y) / det, (-fx.y * f.x + fx.x * f.y) / det);
    n -= step;
    if (std::abs(step.x) + std::abs(step.y) < 1e-15) break;
  }
  // Ray s (n.x, n.y, 1) meets the plane R (X, Y, 0) + (0, 0, D): X r1 + Y r2 -
  // s ray = -(0, 0, D).
  const cv::Matx33d a(rotation_(0, 0), rotation_(0, 1), -n.x, rotation_(1, 0), rotation_(1, 1), -n.y, rotation_(2, 0),
                      rotation_(2, 1), -1.0);
  const cv::Vec3d sol = a.solve(cv::Vec3d(0, 0, -distance_mm_), cv::DECOMP_LU);
  return {sol[0], sol[1]};
}

double LensModel::pixels_per_mm_at(cv::Point2d mm, double angle_rad) const {
  const double h = 0.01;
  const cv::Point2d d(std::cos(angle_rad) * h, std::sin(angle_rad) * h);
  const cv::Point2d a = to_px(mm - d), b = to_px(mm + d);
  return std::hypot(b.x - a.x, b.y - a.y) / (2 * h);
}

}  // namespace rice::sim
