// HYBRIDHIST (§3.3.1): Otsu per tile with hard tile thresholds, the tiled
// method before SMOOTHHYBRIDHIST's Gaussian.
//
// As in the thesis, a tile whose histogram has fewer than two peaks (§3.3.1
// peak detector), or (ours) whose class above the Otsu threshold does not
// stand clear of the background noise (foreground_threshold), is forced to
// background. This is the thesis's HYBRIDHIST,
// kept as its baseline: it loses the end of a kernel poking into an otherwise
// empty tile (see smooth_hybrid_hist.h for why SMOOTHHYBRIDHIST does not), and
// a kernel across a tile border sees two different thresholds (a step in its
// contour). A frame with no tile holding foreground is all background.
#pragma once

#include <opencv2/core.hpp>

#include "smooth_hybrid_hist.h"

namespace rice {

// Writes the binary (255 foreground, 0 background) of gray, (re)allocated as
// CV_8UC1 of gray's size: pixel > its tile's Otsu threshold, or 0 in an empty
// tile. Uses tiles_x, tiles_y and peak_eta of params (the smoothing fields are
// validated but unused). Throws std::invalid_argument for an empty or
// non-CV_8UC1 gray or invalid parameters.
void segment_hybrid_hist(const cv::Mat& gray, const SmoothHybridHistParams& params, cv::Mat& binary);

}  // namespace rice
