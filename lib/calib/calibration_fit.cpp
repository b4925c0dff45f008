#include "calibration_fit.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "prm_model.h"

namespace rice {

Calibration uncalibrated(const TargetDetection& detection, const CalibrationFitParams& params) {
  if (params.uncalibrated_pixels_per_mm > 0) return Calibration::uniform(params.uncalibrated_pixels_per_mm);
  if (!(detection.pitch_px_estimate > 0))
    throw std::invalid_argument("no pitch estimate in the detection for the uncalibrated scale");
  return Calibration::uniform(detection.pitch_px_estimate / detection.pitch_mm);
}

Calibration fit_calibration(const TargetDetection& detection, cv::Size image_size, const CalibrationFitParams& params) {
  switch (params.method) {
    case CalibrationMethod::uniform:
      return uncalibrated(detection, params);
    case CalibrationMethod::prm:
      return Calibration(std::make_shared<PrmModel>(PrmModel::fit(detection, params.prm_degree)), image_size);
    case CalibrationMethod::lse:
    case CalibrationMethod::slse: {
      LatticeScaleParams p;
      p.smoothed = params.method == CalibrationMethod::slse;
      p.kernel_size = params.slse_kernel_size;
      p.sigma = params.slse_sigma;
      p.interpolate = params.lattice_interpolate;
      return Calibration(std::make_shared<LatticeScaleModel>(LatticeScaleModel::fit(detection, p)), image_size);
    }
    case CalibrationMethod::bdm:
      return Calibration(std::make_shared<BrownModel>(BrownModel::fit(detection, params.bdm)), image_size);
  }
  throw std::invalid_argument("unknown calibration method");
}

CalibrationFit fit_calibration(const cv::Mat& gray, const TargetParams& target, const CalibrationFitParams& params) {
  TargetDetection detection = detect_target(gray, target);
  Calibration calibration = fit_calibration(detection, gray.size(), params);
  CalibrationFit fit{calibration, detection, {}, {}, {}};
  fit.before = evaluate_calibration(detection, uncalibrated(detection, params), params.pair_distance_mm);
  fit.after = evaluate_calibration(detection, calibration, params.pair_distance_mm);
  // The uniform scale has its origin at pixel (0, 0), not on the lattice: no
  // residuals for it.
  for (const auto& c : detection.points) {
    if (params.method == CalibrationMethod::uniform) break;
    const cv::Point2d e = calibration.to_mm(c.image_px) - c.world_mm;
    fit.residuals_um.push_back(1000.0 * std::hypot(e.x, e.y));
  }
  return fit;
}

}  // namespace rice
