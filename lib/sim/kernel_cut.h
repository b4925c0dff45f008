// Broken kernels made by cutting real photo kernels (kernel_photos.h) across
// their length: straight, slanted or jagged breaks, the kept piece's truth
// measured again on its own mask at the photo's resolution.
#pragma once

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "kernel_photos.h"

namespace rice::sim {

enum class BreakType { straight, slanted, jagged };
const char* to_string(BreakType type);

struct CutParams {
  double min_fraction = 0.25;   // the cut crosses the length at a fraction uniform in
  double max_fraction = 0.75;   // [min_fraction, max_fraction] of it from the kept end
  double max_slant_deg = 35.0;  // slanted and jagged cuts: tilt from perpendicular, uniform in +-this
  int min_jag_vertices = 2;     // jagged: random vertices across the kernel's width
  int max_jag_vertices = 5;
  double jag_amplitude_share = 0.06;  // jagged: vertices off the cut line by up to this share of the length
  // A fragment is broken by definition: shorter than this share of its
  // parent's length and of the reference length (the variety's median whole
  // kernel: the standards' broken kernel is under 3/4 of the average whole
  // kernel, and the chain's rule is length < 3/4 of the head length).
  double broken_limit_share = 0.75;
  int max_attempts = 20;  // draws before the fraction is forced down to min_fraction
};

// One cut of a kernel whose Feret ends are end0, end1 (patch pixels).
struct CutSpec {
  BreakType type = BreakType::straight;
  double fraction = 0.5;   // the cut line meets the Feret axis at this share of the length from the kept end
  double slant_rad = 0.0;  // tilt of the cut line from perpendicular to the axis
  bool keep_end0 = true;   // which end the kept piece holds
  // Jagged: vertices (s, d) at s along the cut line from the axis crossing
  // and d along the axis, in shares of the length; the crossing itself is a
  // vertex with d = 0, so the kept piece holds the axis up to the cut.
  std::vector<cv::Point2d> jag;
};

struct CutKernel {
  cv::Mat mask;           // CV_8U, the parent's patch size: the kept piece (one connected part)
  OutlineMeasure truth;   // of the kept piece: measure_outline(cut_outline(...))
  CutSpec spec;
  double parent_length_px = 0.0;
};

// The kept side of the break under spec: a polygon (patch pixels, pixel
// (u, v) covering [u, u+1) x [v, v+1)) reaching far beyond the parent.
std::vector<cv::Point2d> kept_side(const OutlineMeasure& parent, const CutSpec& spec);

// The kept piece of parent.mask under spec (its largest 8-connected part).
cv::Mat cut_mask(const cv::Mat& mask, const OutlineMeasure& parent, const CutSpec& spec);

// The kept piece's truth outline: the parent's smooth outline (mask_outline,
// the same as the whole kernel's) where it is kept, and the break exactly,
// corners included. It is the half-level iso-contour of min(the blurred
// parent mask, 0.5 + the signed distance to the kept side in photo pixels),
// sampled at kCutOutlineUpsample x the photo's resolution (the blurred mask
// bilinearly interpolated): the break is not rounded by the blur, which cuts
// every sharp corner of a cut mask (by about 0.3 photo px on the bisector of
// a right angle). The largest outline; empty for an empty mask.
constexpr int kCutOutlineUpsample = 2;
std::vector<cv::Point2d> cut_outline(const cv::Mat& parent_mask, const std::vector<cv::Point2d>& kept,
                                     double blur_sigma_px);

// A random cut (type, fraction, slant, jag, end each uniform) of parent whose
// piece is shorter than broken_limit_share of the shorter of parent's length
// and reference_length_px (0: parent's): draws again (up to max_attempts)
// while it is not. Throws std::invalid_argument for invalid params.
CutKernel cut_kernel(const PhotoKernel& parent, const CutParams& params, std::mt19937_64& rng,
                     const KernelPhotoParams& measure_params = {}, double reference_length_px = 0.0);

void validate(const CutParams& params);

}  // namespace rice::sim
