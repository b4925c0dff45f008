// Curvature histogram (CH, §2.6.1 after [78]): how sharply a kernel outline
// turns, as a histogram of the turning angle along the contour. Broken ends
// meet the sides in sharp corners (§5.2: "defined by having sharp edges"),
// which whole kernels do not have.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice {

struct CurvatureHistogramParams {
  int bins = 16;                 // §5.2 Exp. 5.5: 16-element features
  int samples_per_bin = 4;       // the contour is resampled to bins * samples_per_bin points (no thesis value)
  double max_turn_rad = 1.5707963267948966;  // histogram range [-max, max]; larger turns go to the end bins
};

// The contour (in mm) is resampled by linear interpolation at
// m = bins * samples_per_bin points evenly spaced along its arc length,
// starting at the start point of orient_contour and running counter-clockwise
// (positive shoelace area). The turning angle at sample i is the signed angle
// from the chord (i-1 -> i) to the chord (i -> i+1), positive where the
// contour is convex; a full contour's angles sum to 2 pi. The histogram has
// `bins` equal bins over [-max_turn_rad, max_turn_rad] (angles beyond go to
// the first or last bin) and is divided by m, so it sums to 1. Scale and
// rotation invariant. Throws std::invalid_argument for bins < 1,
// samples_per_bin < 1, max_turn_rad outside (0, pi], or a contour
// orient_contour refuses.
std::vector<double> curvature_histogram(const std::vector<cv::Point2d>& contour_mm,
                                        const CurvatureHistogramParams& params = {});

}  // namespace rice
