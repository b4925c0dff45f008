// Contours from edge detectors (§2.3, §3.3): EDGELOG (Laplacian of Gaussian)
// and EDGECANNY (Canny), each turned into a region image by filling what its
// edges enclose.
#pragma once

#include <opencv2/core.hpp>

namespace rice {

struct EdgeParams {
  // §2.3: "fine tuning is possible ... with the size and strength of the
  // Gaussian smoothing filter"; the thesis gives no values.
  double log_sigma = 2.0;       // px; the Gaussian of EDGELOG
  double log_threshold = 0.25;  // grey levels / px^2; a step of 4 grey levels at sigma 2 reaches it
  double canny_sigma = 1.0;     // px; the Gaussian before Canny (0: none)
  double canny_low = 50.0;      // hysteresis thresholds on the L2 magnitude of the 3x3 Sobel gradient,
  double canny_high = 100.0;    // which is 4x the step height at a sharp edge: 100 is a 25 grey-level step
};

// Throws std::invalid_argument naming the field: log_sigma > 0, log_threshold
// >= 0, canny_sigma >= 0, 0 <= canny_low <= canny_high, all finite.
void validate(const EdgeParams& params);

// Sets to 255 every background (0) pixel of binary (CV_8UC1) that cannot be
// reached from the frame border through 4-connected background: what closed
// foreground boundaries enclose. (An 8-connected foreground ring is closed
// exactly when the background inside is 4-separated from the outside.)
void fill_enclosed_background(cv::Mat& binary);

// EDGELOG: L = Laplacian (3x3) of the frame smoothed by a Gaussian of
// log_sigma. A bright kernel on a dark background has L < 0 on its bright
// side of the edge (down to the zero crossing at the edge, the half-contrast
// line of a blurred step) and L > 0 on the dark side; inside a flat body L is
// about 0. Foreground is L < -log_threshold, i.e. the band inside each edge,
// then filled by fill_enclosed_background. The band's outer boundary lies
// within log_threshold / (slope of L at the crossing) of the zero crossing:
// 0.03 px for a 170 grey-level step at sigma 2. gray is CV_8UC1, or CV_32FC1
// for real grey levels (a 16-bit frame in bin units, grey_binning.h).
void segment_log(const cv::Mat& gray, const EdgeParams& params, cv::Mat& binary);

// EDGECANNY: cv::Canny (L2 gradient, 3x3 Sobel) on the frame smoothed by a
// Gaussian of canny_sigma; the edge map is closed by a 3x3 morphological
// closing (bridges one-pixel gaps) and filled by fill_enclosed_background.
// An edge with a wider gap encloses nothing and stays a thin line (an object
// of a few hundred pixels at most, or dust). 8-bit only (cv::Canny); the
// segmenter gives it a 16-bit frame's bins (grey_binning.h).
void segment_canny(const cv::Mat& gray, const EdgeParams& params, cv::Mat& binary);

}  // namespace rice
