// The calibration file: a fitted calibration on disk, versioned and
// self-describing, in OpenCV's YAML (cv::FileStorage), so that OpenCV and any
// YAML reader can open it. Doubles are written with 17 significant digits:
// a calibration read back maps every point exactly as the one written.
//
//   %YAML:1.0
//   ---
//   format: rice-calibration        # always this
//   version: 1                      # kCalibrationFileVersion; other versions
//   are refused method: prm                     # uniform | prm | lse | slse |
//   bdm (to_string(CalibrationMethod)) image_width: 1360               # the
//   frame size the model was fitted for (0 x 0: any, uniform only)
//   image_height: 1024
//   # one block, named after the method:
//   uniform: { pixels_per_mm: 12. }
//   prm: { degree: 3, centre_px: [ u, v ], scale_px: s,      # eq. 3.3, 3.4 in
//   normalised coordinates
//          x: [ x00, x10, x01, x20, x11, x02, x30, x21, x12, x03 ], y: [ y00,
//          ... ] }
//   lse / slse: { pitch_mm: 2., kernel_size: 7, sigma: 2., interpolate: 1,
//          nodes: !!opencv-matrix (n x 10: column, row, u, v, X, Y, col_step_u,
//          col_step_v,
//                                  row_step_u, row_step_v; the steps smoothed
//                                  for slse) }
//   bdm: { camera_matrix: 3x3, distortion: [ k1, k2, p1, p2, k3 ],
//   plane_from_normalised: 3x3,
//          inverse_iterations: 20 }
//   # optional: the figures of merit of the fit (figures_of_merit.h), in
//   microns figures_of_merit: { pair_distance_mm: 12., horizontal: { pairs,
//   true_mm, mean_mm, eps_sigma_um,
//          eps_mu_um }, vertical: ..., orthogonal: ..., diagonal: ..., all: ...
//          }
#pragma once

#include <stdexcept>
#include <string>

#include "calibration.h"
#include "figures_of_merit.h"

namespace rice {

constexpr int kCalibrationFileVersion = 1;

// Missing, unreadable, corrupt or of another version: what() names the file and
// what is wrong.
class CalibrationFileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws CalibrationFileError when the file cannot be written.
void write_calibration_file(const std::string &path,
                            const Calibration &calibration,
                            const FiguresOfMerit *after = nullptr);
// Throws CalibrationFileError.
Calibration read_calibration_file(const std::string &path);
// The figures of merit stored in the file, if any (returns false when there are
// none). Throws CalibrationFileError naming the file for one that cannot be
// read or whose figures are not the maps written there.
bool read_calibration_figures(const std::string &path, FiguresOfMerit &figures);

} // namespace rice
