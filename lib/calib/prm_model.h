// PRM, the Parametric Regression Model of §3.1.4: world X and Y on the chute
// plane as polynomials of the image coordinates (u, v), third degree by
// default (eq. 3.3, 3.4), fitted by linear least squares on the control
// points. (The thesis calls the fit "non-linear least squares"; the model is
// linear in its coefficients, so the least-squares solution is exact: Eigen's
// column-pivoting QR.) The image coordinates are normalised, u_n = (u - c_u) /
// s, with c the image centre and s half the larger image side, so that the
// powers stay near 1 and the normal equations well conditioned.
#pragma once

#include <vector>

#include "calibration.h"
#include "calibration_target.h"

namespace rice {

class PrmModel final : public PlaneModel {
public:
  // Terms u^a v^b with a + b <= degree, in the order of eq. 3.3: by degree,
  // then by falling power of u (1, u, v, u^2, uv, v^2, u^3, u^2 v, u v^2, v^3
  // for degree 3).
  static int term_count(int degree) { return (degree + 1) * (degree + 2) / 2; }

  // From coefficients (a calibration file). Throws std::invalid_argument unless
  // degree is in [1, 6], scale_px > 0 and both vectors hold term_count(degree)
  // finite values.
  PrmModel(int degree, cv::Point2d centre_px, double scale_px,
           std::vector<double> x_coefficients,
           std::vector<double> y_coefficients);
  // Least squares on the control points. Throws std::invalid_argument with
  // fewer than 2 * term_count(degree) points.
  static PrmModel fit(const TargetDetection &detection, int degree = 3);

  CalibrationMethod method() const override { return CalibrationMethod::prm; }
  cv::Point2d to_mm(cv::Point2d px) const override;
  cv::Matx22d jacobian(cv::Point2d px) const override; // analytic

  int degree() const { return degree_; }
  cv::Point2d centre_px() const { return centre_; }
  double scale_px() const { return scale_; }
  const std::vector<double> &x_coefficients() const { return x_; }
  const std::vector<double> &y_coefficients() const { return y_; }

private:
  int degree_;
  cv::Point2d centre_;
  double scale_;
  std::vector<double> x_, y_;
};

} // namespace rice
