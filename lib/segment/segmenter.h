// The single entry point of contour extraction (§3.3): the nine segmentation
// methods of §2.3 / §3.3, each giving a binary image for the post filters of
// §3.3.2 (post_filters.h).
//
// Empty-frame guarantee, for every method: a frame with no kernel yields no
// foreground. How each method knows:
//   smoothhybridhist, hybridhist  their own tile test (foreground_threshold:
//                                 the §3.3.1 peak detector and the foreground
//                                 class's contrast to the background noise):
//                                 a frame without a tile holding foreground
//                                 is empty;
//   every other method            the same test, made first on the frame's
//                                 tile histograms (any_tile_holds_foreground):
//                                 no tile holding foreground, all background. For the
//                                 global methods this is also what makes
//                                 the threshold meaningful: Otsu, intermeans
//                                 and minimum error always split a histogram,
//                                 noise alone included (Figure 3.14).
// The tile grid of the test is tiles_x x tiles_y with peak_eta, shared with
// the tiled methods.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "edge_segment.h"
#include "local_threshold.h"
#include "smooth_hybrid_hist.h"

namespace rice {

enum class SegmentMethod {
  naive,             // NAIVETHRESH: intermeans global threshold (global_threshold.h)
  globalhist,        // GLOBALHIST: Otsu global threshold (histogram.h)
  minerror,          // MINERRORTHRESH: Kittler-Illingworth global threshold (global_threshold.h)
  hybridhist,        // HYBRIDHIST: Otsu per tile, hard tile thresholds (hybrid_hist.h)
  smoothhybridhist,  // SMOOTHHYBRIDHIST: Otsu per tile, Gaussian-smoothed, interpolated (smooth_hybrid_hist.h)
  localvar,          // LOCALVAR: Niblack (local_threshold.h)
  localvarratio,     // LOCALVARRATIO: Sauvola with integral images (local_threshold.h)
  log,               // EDGELOG: Laplacian of Gaussian, filled (edge_segment.h)
  canny,             // EDGECANNY: Canny edges, closed and filled (edge_segment.h)
};

// Every method, in the order of Tables 3.7 to 3.9.
const std::vector<SegmentMethod>& all_segment_methods();

// "naive", "globalhist", ... (the enum's names, the element's method nicks).
const char* to_string(SegmentMethod method);
// The thesis's name: "NAIVETHRESH", "GLOBALHIST", ..., "EDGECANNY".
const char* thesis_name(SegmentMethod method);
// What the method does, in a few words (the element's enum descriptions).
const char* summary(SegmentMethod method);
// The method named by to_string's name; throws std::invalid_argument listing
// the valid names otherwise.
SegmentMethod parse_segment_method(const std::string& name);

struct SegmentParams {
  // SMOOTHHYBRIDHIST is the default: the thesis's lowest ME, SEME and MHD of
  // all nine in Experiments 3.6 and 3.7 (Tables 3.7, 3.8). In ours
  // (docs/segmentation.md) no method is lower on all three in both
  // experiments; GLOBALHIST matches it under mild fall-off and loses to it
  // under strong fall-off.
  SegmentMethod method = SegmentMethod::smoothhybridhist;
  SmoothHybridHistParams tiles;  // tile grid and peak_eta: the tiled methods and every method's empty-frame test
  LocalThresholdParams local;    // localvar, localvarratio
  EdgeParams edge;               // log, canny
};

// Throws std::invalid_argument naming the invalid field.
void validate(const SegmentParams& params);

// Writes the binary (255 foreground, 0 background; CV_8UC1 of gray's size,
// reallocated if needed) of a frame (any row stride) by params.method.
// gray is CV_8UC1, or CV_16UC1 for Mono10/12/16 cameras (GRAY16_LE): a 16-bit
// frame is binned over its occupied range into 256 bins of 2^shift counts
// (grey_binning.h, docs/segmentation.md "16-bit frames"), and
//   naive, globalhist, minerror,   histograms and thresholds on the bins; the
//   hybridhist, smoothhybridhist   compare on the bins is exactly the compare of
//                                  the 16-bit pixels at grey16_threshold(t)
//   localvar, localvarratio        on the 16-bit levels in bin units, unrounded
//                                  ((p - offset) / 2^shift, exact in float)
//   log, canny                     on the bins (cv::Canny is 8-bit only; the LoG
//                                  as canny: edge detectors make specks of
//                                  sub-bin rounding noise, measured in
//                                  docs/segmentation.md)
// so every parameter in grey levels (sauvola_range, log_threshold, canny_low,
// canny_high) is in bins, i.e. relative to the frame's occupied range as for an
// 8-bit frame spanning it, and the empty-frame test is made on the bins' tile
// histograms. Throws std::invalid_argument for an empty gray of another type or
// invalid parameters.
void segment_frame(const cv::Mat& gray, const SegmentParams& params, cv::Mat& binary);

}  // namespace rice
