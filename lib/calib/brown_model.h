// BDM: Brown's distortion model (§2.2, eq. 2.8, 2.9) with the camera
// intrinsics and the pose of the chute plane, fitted on the single view of the
// planar target by cv::calibrateCamera (Zhang's method with Levenberg-
// Marquardt refinement, the full optimisation Heikkila describes [35]).
//
// to_mm inverts the distortion by the fixed-point iteration of eq. 2.10, 2.11
// (x' <- (x'' - 2 p1 x'y' - p2 (R^2 + 2x'^2)) / (1 + k1 R^2 + k2 R^4 + k3 R^6),
// and likewise for y'; the thesis prints "+ phi_2" in eq. 2.10, but the
// inverse of eq. 2.8 subtracts the tangential term, as OpenCV does), then
// back-projects the undistorted normalised point onto the plane through the
// plane homography H = [r1 r2 t] of the fitted pose.
//
// A single fronto-parallel view leaves the focal length and the distance to
// the plane nearly interchangeable (only their ratio, the scale, is seen), so
// the focal length is fixed at focal_px (the lens focal length over the pixel
// pitch; a guess is enough: radial terms rescale with it exactly) and the rest
// (principal point, k1..k3, p1, p2, pose) is fitted.
#pragma once

#include <array>

#include "calibration.h"
#include "calibration_target.h"

namespace rice {

// More inverse iterations than any lens needs (the thesis: four suffice); a
// calibration file asking for more is refused.
constexpr int kMaxInverseIterations = 1000;

struct BrownFitParams {
  double focal_px = 0.0;  // fixed focal length; 0 = the larger image side
  bool fix_principal_point = false;
  int inverse_iterations = 20;  // eq. 2.10, 2.11 (the thesis: "four iterations are sufficient")
};

class BrownModel final : public PlaneModel {
 public:
  // camera: [fx 0 cx; 0 fy cy; 0 0 1]; distortion (k1, k2, p1, p2, k3),
  // OpenCV's order; plane_from_normalised: H^-1, undistorted normalised (x, y,
  // 1) to plane (X, Y, 1) up to scale. Throws std::invalid_argument on
  // non-finite values or fx, fy <= 0 or iterations outside [1, kMaxInverseIterations].
  BrownModel(cv::Matx33d camera, std::array<double, 5> distortion, cv::Matx33d plane_from_normalised,
             int inverse_iterations = 20);
  // Throws std::invalid_argument with fewer than 20 control points or when
  // OpenCV fails.
  static BrownModel fit(const TargetDetection& detection, const BrownFitParams& params = {},
                        double* rms_reprojection_px = nullptr);

  CalibrationMethod method() const override { return CalibrationMethod::bdm; }
  cv::Point2d to_mm(cv::Point2d px) const override;

  const cv::Matx33d& camera() const { return camera_; }
  const std::array<double, 5>& distortion() const { return distortion_; }
  const cv::Matx33d& plane_from_normalised() const { return plane_from_normalised_; }
  int inverse_iterations() const { return iterations_; }

 private:
  cv::Matx33d camera_;
  std::array<double, 5> distortion_;
  cv::Matx33d plane_from_normalised_;
  int iterations_;
};

}  // namespace rice
