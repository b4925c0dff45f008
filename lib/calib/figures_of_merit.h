// Figures of merit of a calibration (§3.1.5, Experiments 3.1-3.3): the
// distances between pairs of control points pair_distance_mm apart on the
// lattice (12 mm, Experiment 3.1), measured through a calibration.
//
//   eps_sigma: standard deviation of the measured distances (§3.1.5: "the
//              statistical standard deviation of all the Euclidean distances")
//   eps_mu:    |d_mu - G_d|, the mean measured distance against the true one
//
// Directions: horizontal (along the target's rows), vertical (along its
// columns), orthogonal (both: the 90 deg rows of Table 3.1), diagonal (pairs
// (n, n) and (n, -n) lattice steps apart, n = pair_distance_mm / pitch: the
// 45 deg rows of Table 3.1, whose true distance is 12 sqrt(2) = 16.97 mm) and
// all (every pair; eps computed on measured minus true distance).
#pragma once

#include <string>
#include <vector>

#include "calibration.h"
#include "calibration_target.h"

namespace rice {

struct DirectionMerit {
  int pairs = 0;
  double true_mm = 0.0;      // G_d (0 for "all", which mixes distances)
  double mean_mm = 0.0;      // d_mu
  double eps_sigma_um = 0.0; // standard deviation of (measured - true), microns
  double eps_mu_um = 0.0;    // |mean(measured - true)|, microns
};

struct FiguresOfMerit {
  double pair_distance_mm = 12.0; // Experiment 3.1
  DirectionMerit horizontal, vertical, orthogonal, diagonal, all;
};

enum class PairDirection { horizontal, vertical, diagonal };

// One measured pair (for the Appendix A plots).
struct PairMeasure {
  PairDirection direction;
  cv::Point2i first, second; // lattice indices
  double true_mm = 0.0;
  double measured_mm = 0.0;
};

// Every pair of control points pair_distance_mm apart along the lattice (and
// diagonally), measured through calibration. Throws std::invalid_argument
// unless pair_distance_mm is a positive multiple of the pitch.
std::vector<PairMeasure> measure_pairs(const TargetDetection &detection,
                                       const Calibration &calibration,
                                       double pair_distance_mm = 12.0);

// The figures of merit of those pairs.
FiguresOfMerit evaluate_calibration(const TargetDetection &detection,
                                    const Calibration &calibration,
                                    double pair_distance_mm = 12.0);

} // namespace rice
