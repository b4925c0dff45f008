// Local adaptive thresholds of §2.3: LOCALVAR (Niblack, eq. 2.17) and
// LOCALVARRATIO (Sauvola), from the mean and standard deviation of a square
// window around each pixel, both read off integral images (Shafait et al.'s
// real-time form, ref. [45]: constant cost per pixel whatever the window).
//
// Polarity: both formulas were written for dark text on light paper
// (foreground below the threshold). Our kernels are bright on a dark
// background, so each is applied to the negative 255 - g, which is the same
// as the mirrored rule on g:
//   Niblack:  foreground where g > mu - k sigma               (k = -0.2: g > mu + 0.2 sigma)
//   Sauvola:  foreground where 255 - g < (255 - mu) (1 + k (sigma / R - 1))
// The window is clipped at the frame border (statistics of the pixels inside).
// Neither rule knows when a window holds only background: Niblack marks about
// 40 % of a flat noisy background as foreground (the share of noise above
// mu + 0.2 sigma), Sauvola none (its threshold falls to half the negative's
// mean when sigma << R). That is the methods' nature, measured in
// docs/segmentation.md, not corrected here; the segmenter's frame-level
// empty-image guard still applies.
#pragma once

#include <opencv2/core.hpp>

namespace rice {

struct LocalThresholdParams {
  int window_px = 51;            // window side, odd; no thesis value: about two kernel widths at 12 px/mm
  double niblack_k = -0.2;       // eq. 2.17: "usually k = -0.2"
  double sauvola_k = 0.5;        // Sauvola and Pietikainen's k (the thesis gives none)
  double sauvola_range = 128.0;  // R, the dynamic range of sigma for 8-bit images (eq. 2.18: 128)
};

// Throws std::invalid_argument naming the field: window_px odd and >= 1,
// finite k values, sauvola_range > 0.
void validate(const LocalThresholdParams& params);

// The window mean and standard deviation of every pixel (CV_32F, gray's
// size), the window clipped at the frame border. gray is CV_8UC1, or CV_32FC1
// for real grey levels (a 16-bit frame in bin units, grey_binning.h: the same
// parameters then mean the same on the frame's occupied range). Throws
// std::invalid_argument for an empty gray of another type or an invalid window.
void local_mean_and_deviation(const cv::Mat& gray, int window_px, cv::Mat& mean, cv::Mat& deviation);

// LOCALVAR: binary (255 / 0, CV_8UC1, gray's size) by Niblack's rule above.
void segment_niblack(const cv::Mat& gray, const LocalThresholdParams& params, cv::Mat& binary);

// LOCALVARRATIO: binary by Sauvola's rule above.
void segment_sauvola(const cv::Mat& gray, const LocalThresholdParams& params, cv::Mat& binary);

}  // namespace rice
