// Segmentation performance metrics of §2.3 against a ground-truth mask: ME
// (eq. 2.19), SEME (eq. 2.20) and MHD (Dubuisson and Jain's modified
// Hausdorff distance, normalised as §2.3 says). Binary and truth are CV_8UC1
// images of one size, non-zero = foreground; each metric is computed over a
// region of interest (the whole image by default), as the thesis scores one
// grain at a time.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rice {

// The foreground edge pixels of a mask (§3.3): foreground pixels with at
// least one 4-neighbour in the background, pixels outside the image counting
// as background. 255 on edge pixels, 0 elsewhere (CV_8UC1, mask's size).
cv::Mat foreground_edges(const cv::Mat& mask);

// eq. 2.19: the share of the ROI's pixels whose class differs between binary
// and truth, in [0, 1].
double misclassification_error(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi);

// eq. 2.20: 1 - |B_e and G_e| / |G_e| over the ROI, with the edges of the
// whole images (foreground_edges), so the ROI border is not an edge. 0 when
// the truth has no edge pixel in the ROI and neither has the binary; 1 when
// only the binary has some.
double edge_mismatch_error(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi);

// Modified Hausdorff distance, in pixels, between the edge pixels A (binary)
// and B (truth) inside the ROI: max(d(A, B), d(B, A)) with d(A, B) the mean
// over a in A of the distance to the nearest b in B (Dubuisson and Jain's
// MHD, the best of their 24 variants for matching shapes). When only one set
// is empty the distance is unbounded; it is capped at the ROI's diagonal, the
// largest distance two pixels in it can have. 0 when both are empty.
double modified_hausdorff_distance(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi);

// §2.3: "a normalised score by dividing each MHD value by the maximum MHD
// value in the set". Returns the values divided by their maximum (all 0 when
// the maximum is 0). Throws std::invalid_argument for a negative or
// non-finite value.
std::vector<double> normalise_by_maximum(const std::vector<double>& values);

// The three scores of one grain.
struct SegmentationScores {
  double misclassification = 0.0;  // ME, eq. 2.19
  double edge_mismatch = 0.0;      // SEME, eq. 2.20
  double hausdorff_px = 0.0;       // MHD before normalisation, px
};

// All three over one ROI. Every function here throws std::invalid_argument
// when binary and truth are not non-empty CV_8UC1 images of one size or the
// ROI is empty or not inside them.
SegmentationScores score_segmentation(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi);

}  // namespace rice
