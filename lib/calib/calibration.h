// A camera calibration (§3.1): the mapping from image pixel coordinates to
// millimetres on the chute plane, whatever model produced it.
//
// The chain calibrates contours, not images (§3.0.1): ricelength maps each
// kernel's contour points through to_mm() and measures in millimetres. The
// models themselves (PRM, LSE, SLSE, BDM; calibration_models.h) fit behind
// the PlaneModel interface; Calibration is the value everyone passes around
// (cheap to copy, immutable, shared between threads).
//
// Without a fitted model the chain uses a uniform scale (pixels_per_mm): the
// same interface, so there is one measuring path, calibrated or not.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rice {

// The scale the chain assumes when nobody set one: the thesis's set-up (§4.2:
// 99 px for the 8.2 mm length limit). ricecalib owns the scale of a stream;
// elements fall back on this, with a warning, only without ricecalib upstream.
constexpr double kDefaultPixelsPerMm = 12.0;

enum class CalibrationMethod {
  uniform,  // no distortion model: one global scale (the UNCALIBRATED rows of Tables 3.1-3.3)
  prm,      // PRM: third-degree polynomial surfaces X(u, v), Y(u, v) (eq. 3.3, 3.4) - the thesis's recommendation
  lse,      // LSE: lattice of scale estimates (§3.1.2)
  slse,     // SLSE: the lattice smoothed by a Gaussian kernel (§3.1.3)
  bdm,      // BDM: Brown's distortion model with intrinsics, iterative inverse (eq. 2.10, 2.11)
};

// "uniform", "prm", "lse", "slse", "bdm".
const char* to_string(CalibrationMethod method);
// The thesis's name: "UNCALIBRATED", "PRM", "LSE", "SLSE", "BDM".
const char* thesis_name(CalibrationMethod method);
// Throws std::invalid_argument listing the valid names.
CalibrationMethod parse_calibration_method(const std::string& name);

// What a fitted model implements. Implementations are immutable after
// construction and safe to call from several threads.
class PlaneModel {
 public:
  virtual ~PlaneModel() = default;
  virtual CalibrationMethod method() const = 0;
  // Image pixel coordinates (x right, y down; pixel centres at integers) to
  // millimetres on the chute plane.
  virtual cv::Point2d to_mm(cv::Point2d px) const = 0;
  // Every point of px, into mm (resized): the same values as to_mm point by
  // point; a model may do it in one pass (the default calls to_mm for each).
  // A name of its own, so that a model's override of to_mm does not hide it.
  virtual void points_to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const;
  // d(mm)/d(px) at px, rows (dX, dY), columns (d/dx, d/dy). The default is a
  // central difference of to_mm over +-0.5 px.
  virtual cv::Matx22d jacobian(cv::Point2d px) const;
};

class Calibration {
 public:
  // The uniform scale: mm = px / pixels_per_mm (origin at pixel (0, 0)).
  // Throws std::invalid_argument unless pixels_per_mm is finite and > 0.
  static Calibration uniform(double pixels_per_mm, cv::Size image_size = cv::Size());
  // Takes a fitted model for frames of image_size (width, height > 0).
  Calibration(std::shared_ptr<const PlaneModel> model, cv::Size image_size);

  CalibrationMethod method() const { return model_->method(); }
  // The frame size the model was fitted for; empty for uniform(), which
  // applies to any size.
  cv::Size image_size() const { return image_size_; }
  const PlaneModel& model() const { return *model_; }

  cv::Point2d to_mm(cv::Point2d px) const { return model_->to_mm(px); }
  void to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const;
  cv::Matx22d jacobian(cv::Point2d px) const { return model_->jacobian(px); }
  // Area in mm^2 of one pixel at px: |det jacobian(px)| (d_g d_h of eq. 4.13).
  double pixel_area_mm2(cv::Point2d px) const;
  // Mean scale in px per mm at px: 1 / sqrt(pixel_area_mm2(px)).
  double pixels_per_mm_at(cv::Point2d px) const;

  // The same view seen in a frame resampled by (sx, sy) (a videoscale
  // downstream of the calibration): a point p of the new frame is the point
  // (p.x / sx, p.y / sy) of the calibrated one. Throws std::invalid_argument
  // unless sx, sy are finite and > 0.
  Calibration scaled(double sx, double sy) const;

 private:
  Calibration(std::shared_ptr<const PlaneModel> model, cv::Size image_size, bool any_size);
  std::shared_ptr<const PlaneModel> model_;
  cv::Size image_size_;
};

}  // namespace rice
