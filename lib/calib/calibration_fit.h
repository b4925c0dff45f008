// Fitting a calibration (§3.1) from an image of the dot-grid target, and its
// figures of merit before and after (§3.1.5).
#pragma once

#include <vector>

#include "brown_model.h"
#include "calibration.h"
#include "calibration_target.h"
#include "figures_of_merit.h"
#include "lattice_scale_model.h"

namespace rice {

struct CalibrationFitParams {
  CalibrationMethod method = CalibrationMethod::prm;  // §3.1.5: PRM is the thesis's recommendation
  int prm_degree = 3;                                 // §3.1.4: "a 3rd degree polynomial"
  int slse_kernel_size = 7;                           // §3.1.3: "such as 7-by-7"
  double slse_sigma = 2.0;                            // §3.1.3, Figure 3.8: strength 2
  bool lattice_interpolate = true;                    // LSE/SLSE: blend the cell corners (lattice_scale_model.h)
  BrownFitParams bdm;                                 // BDM options
  // The UNCALIBRATED figures ("before", and method uniform): Table 3.1 uses a
  // global 12 px/mm (its caption); 0 = the scale estimated from the target, psi
  // = d_mu / G_d (§3.1.5).
  double uncalibrated_pixels_per_mm = 12.0;
  double pair_distance_mm = 12.0;  // Experiment 3.1
};

struct CalibrationFit {
  Calibration calibration;
  TargetDetection detection;
  FiguresOfMerit before;             // uniform scale (uncalibrated_pixels_per_mm)
  FiguresOfMerit after;              // the fitted model, on the same control points
  std::vector<double> residuals_um;  // per control point: |to_mm(u) - W| in
                                     // microns (empty for uniform)
};

// The uniform scale of the UNCALIBRATED case for this detection: params' value,
// or psi = d_mu / G_d of the neighbour spacings when that is 0.
Calibration uncalibrated(const TargetDetection& detection, const CalibrationFitParams& params);

// Throws std::invalid_argument when the method cannot be fitted on these
// points.
Calibration fit_calibration(const TargetDetection& detection, cv::Size image_size, const CalibrationFitParams& params);

// Detects the target (throws TargetNotFound) and fits.
CalibrationFit fit_calibration(const cv::Mat& gray, const TargetParams& target, const CalibrationFitParams& params);

}  // namespace rice
