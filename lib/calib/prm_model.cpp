#include "prm_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's triangular product (instantiated by the QR
// solve below); the warning is in Eigen's header, not here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

namespace rice {

namespace {

// Monomials of (u, v) in eq. 3.3 order, and their derivatives.
void monomials(int degree, double u, double v, double* m, double* du = nullptr, double* dv = nullptr) {
  int k = 0;
  for (int d = 0; d <= degree; ++d) {
    for (int b = 0; b <= d; ++b) {
      const int a = d - b;
      m[k] = std::pow(u, a) * std::pow(v, b);
      if (du) du[k] = a > 0 ? a * std::pow(u, a - 1) * std::pow(v, b) : 0.0;
      if (dv) dv[k] = b > 0 ? b * std::pow(u, a) * std::pow(v, b - 1) : 0.0;
      ++k;
    }
  }
}

}  // namespace

PrmModel::PrmModel(int degree, cv::Point2d centre_px, double scale_px, std::vector<double> x_coefficients,
                   std::vector<double> y_coefficients)
    : degree_(degree),
      centre_(centre_px),
      scale_(scale_px),
      x_(std::move(x_coefficients)),
      y_(std::move(y_coefficients)) {
  if (degree < 1 || degree > 6) throw std::invalid_argument("PRM degree must be in [1, 6]");
  if (!(scale_px > 0) || !std::isfinite(scale_px) || !std::isfinite(centre_px.x) || !std::isfinite(centre_px.y))
    throw std::invalid_argument("PRM normalisation: scale must be > 0 and the centre finite");
  const size_t n = static_cast<size_t>(term_count(degree));
  if (x_.size() != n || y_.size() != n)
    throw std::invalid_argument("PRM of degree " + std::to_string(degree) + " needs " + std::to_string(n) +
                                " coefficients for X and for Y");
  for (size_t k = 0; k < n; ++k)
    if (!std::isfinite(x_[k]) || !std::isfinite(y_[k])) throw std::invalid_argument("PRM coefficients must be finite");
}

PrmModel PrmModel::fit(const TargetDetection& detection, int degree) {
  if (degree < 1 || degree > 6) throw std::invalid_argument("PRM degree must be in [1, 6]");
  const int terms = term_count(degree);
  const int n = static_cast<int>(detection.points.size());
  if (n < 2 * terms)
    throw std::invalid_argument("PRM of degree " + std::to_string(degree) + " needs at least " +
                                std::to_string(2 * terms) + " control points (got " + std::to_string(n) + ")");
  const cv::Point2d centre(0.5 * (detection.image_size.width - 1), 0.5 * (detection.image_size.height - 1));
  const double scale = 0.5 * std::max(detection.image_size.width, detection.image_size.height);
  Eigen::MatrixXd a(n, terms);
  Eigen::MatrixXd b(n, 2);
  std::vector<double> row(static_cast<size_t>(terms));
  for (int i = 0; i < n; ++i) {
    const ControlPoint& c = detection.points[static_cast<size_t>(i)];
    monomials(degree, (c.image_px.x - centre.x) / scale, (c.image_px.y - centre.y) / scale, row.data());
    for (int k = 0; k < terms; ++k) a(i, k) = row[static_cast<size_t>(k)];
    b(i, 0) = c.world_mm.x;
    b(i, 1) = c.world_mm.y;
  }
  const Eigen::MatrixXd solution = a.colPivHouseholderQr().solve(b);
  std::vector<double> x(static_cast<size_t>(terms)), y(static_cast<size_t>(terms));
  for (int k = 0; k < terms; ++k)
    x[static_cast<size_t>(k)] = solution(k, 0), y[static_cast<size_t>(k)] = solution(k, 1);
  return PrmModel(degree, centre, scale, std::move(x), std::move(y));
}

cv::Point2d PrmModel::to_mm(cv::Point2d px) const {
  double m[28];
  monomials(degree_, (px.x - centre_.x) / scale_, (px.y - centre_.y) / scale_, m);
  double x = 0, y = 0;
  for (size_t k = 0; k < x_.size(); ++k) x += x_[k] * m[k], y += y_[k] * m[k];
  return {x, y};
}

cv::Matx22d PrmModel::jacobian(cv::Point2d px) const {
  double m[28], du[28], dv[28];
  monomials(degree_, (px.x - centre_.x) / scale_, (px.y - centre_.y) / scale_, m, du, dv);
  cv::Matx22d j = cv::Matx22d::zeros();
  for (size_t k = 0; k < x_.size(); ++k) {
    j(0, 0) += x_[k] * du[k];
    j(0, 1) += x_[k] * dv[k];
    j(1, 0) += y_[k] * du[k];
    j(1, 1) += y_[k] * dv[k];
  }
  return j * (1.0 / scale_);
}

}  // namespace rice
