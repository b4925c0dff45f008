// The simulator's forward camera model (§2.2, eq. 2.3-2.9): a point on the
// chute plane in millimetres to its distorted image position in pixels, so
// that calibration (§3.1) can be tested against known truth.
//
//   plane (X, Y) mm, origin under the principal point, x right, y down
//   -> tilt: the plane rotated by tilt_x_deg about x, then tilt_y_deg about y
//   -> pinhole at working distance D = focal_px / pixels_per_mm (mm), so that
//   the
//      scale at the principal point is pixels_per_mm: x' = Xc / Zc, y' = Yc /
//      Zc
//   -> Brown's model (eq. 2.8, 2.9, OpenCV's sign convention for p1, p2):
//      x'' = x'(1 + k1 R^2 + k2 R^4 + k3 R^6) + 2 p1 x'y' + p2 (R^2 + 2 x'^2)
//      y'' = y'(1 + k1 R^2 + k2 R^4 + k3 R^6) + p1 (R^2 + 2 y'^2) + 2 p2 x'y'
//   -> u = focal_px x'' + c_u, v = focal_px y'' + c_v (eq. 2.6, 2.7),
//      (c_u, c_v) = image centre + principal_point_offset_px.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rice::sim {

// Flat so that an element can map it to properties one to one.
struct LensParams {
  std::string preset = "none";                      // the preset these values came from (informational)
  double pixels_per_mm = 12.0;                      // scale at the principal point (§4.2: 12 px/mm)
  double focal_px = 0.0;                            // focal length in pixels; 0 = no perspective, no
                                                    // distortion (identity lens)
  cv::Point2d principal_point_offset_px{0.0, 0.0};  // from the image centre
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;              // radial (eq. 2.8, 2.9: theta_1..3)
  double p1 = 0.0, p2 = 0.0;                        // tangential (phi_1, phi_2)
  double tilt_x_deg = 0.0;                          // rotation of the chute plane about the image x axis
  double tilt_y_deg = 0.0;                          // ... and about the y axis
};

// "none", "8mm", "16mm" (the lenses of Table 3.2, at pixels_per_mm):
//  - none: a uniform scale, no distortion.
//  - 8mm: focal 1240 px (8 mm / 6.45 um pixels of a 1360x1024 sensor), strong
//  barrel distortion
//    k1 = -0.105, k2 = 0.01, small tangential terms, a 0.3 deg tilt and a 6 px
//    offset of the principal point; at 12 px/mm the uncalibrated eps_sigma of
//    12 mm pairs is about 250 um (Table 3.2: 249.6 um).
//  - 16mm: focal 2480 px, k1 = -0.135 (mild: corner radius 0.34 in normalised
//  units),
//    0.2 deg tilt; about 80 um uncalibrated (Table 3.2: 80.8 um).
// Throws std::invalid_argument listing the names.
LensParams lens_preset(const std::string& name, double pixels_per_mm = 12.0);
std::vector<std::string> lens_preset_names();

class LensModel {
 public:
  // Throws std::invalid_argument unless the parameters are finite,
  // pixels_per_mm > 0, focal_px >= 0, |tilt| < 30 deg and the image size is
  // positive.
  LensModel(const LensParams& params, cv::Size image_size);
  const LensParams& params() const { return params_; }
  cv::Size image_size() const { return image_size_; }
  // No perspective and no distortion: to_px is the uniform scale about the
  // centre.
  bool is_identity() const { return identity_; }
  cv::Point2d principal_point() const { return principal_point_; }

  // Plane mm to distorted image pixels.
  cv::Point2d to_px(cv::Point2d plane_mm) const;
  // Image pixels to plane mm: the inverse of to_px (Newton iterations on the
  // distortion, then back-projection onto the plane), to 1e-9 px.
  cv::Point2d to_mm(cv::Point2d image_px) const;
  // Local scale at a plane point: px per mm along the direction (cos a, sin a).
  double pixels_per_mm_at(cv::Point2d plane_mm, double angle_rad) const;

 private:
  cv::Point2d distort(cv::Point2d normalised) const;
  LensParams params_;
  cv::Size image_size_;
  bool identity_ = true;
  cv::Point2d principal_point_;
  double distance_mm_ = 0.0;
  cv::Matx33d rotation_;  // plane frame to camera frame
};

}  // namespace rice::sim
