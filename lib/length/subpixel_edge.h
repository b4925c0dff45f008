// Sub-pixel boundary: each boundary pixel of a segmented object moved to the
// grey-level edge along the local outward normal.
//
// The segmented contour's points are pixel centres, so an outline read from
// them is quantised to the pixel grid; measuring the object as the union of
// its pixel squares reads rounded tips about 0.8 px long (docs/length.md).
// The grey levels hold the edge's position below a pixel (a pixel the edge
// crosses is lit in proportion to the share it covers, §3.2's quantisation
// model), so the edge is taken where the grey profile across it crosses half
// the contrast between the kernel's level just inside (the rim, for
// dark-field kernels) and the background just outside: the classical
// half-contrast edge, which does not depend on the segmentation's threshold.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

// Where on the grey profile across the edge the edge is.
enum class EdgeLocator {
  half_contrast,  // where the profile crosses half the contrast, linearly interpolated between samples
  area,           // as far beyond the inner level as the profile, scaled to 1 inside and 0 outside, holds area
};

struct SubpixelEdgeParams {
  EdgeLocator locator = EdgeLocator::area;
  int tangent_half_window = 3;   // boundary points on either side for the tangent (its normal is the search line)
  double inside_px = 2.5;        // the grey profile runs from this far inside the boundary pixel centre ...
  double outside_px = 3.0;       // ... to this far outside, along the outward normal
  double sample_step_px = 0.5;   // spacing of the profile's samples (bilinear interpolation)
  // A point is kept at its pixel centre unless (inner - background) >= this share of the inner level
  // (any bit depth; dark-field kernels give about 0.9).
  double min_relative_contrast = 0.25;
  // Corners (restore_corners below): a half-contrast contour cuts every convex
  // corner (by 0.29 px on the bisector of a right angle for an area-sampled
  // edge), which shortens a broken kernel's corner-to-corner caliper.
  // On by default: it brings broken pieces' corner-to-corner length to the
  // whole kernels' level and leaves round tips as they are (docs/length.md,
  // "Sharp corners"; about 25 us per kernel).
  bool restore_corners = true;
  int corner_gap_points = 2;            // points on either side of a corner left out of the side lines (its rounding)
  int corner_side_points = 6;           // points in each side line
  double corner_min_turn_deg = 40.0;    // the side lines turn at least this much at a corner (a cut: 55-125)
  double corner_max_side_turn_share = 0.25;  // each side's halves turn at most this share of it (a round tip: 0.3)
  double corner_max_shift_px = 1.5;     // the corner lies at most this far from the boundary point it replaces
  // A sharp corner only: the lines meet at most this / sin(half the corner's
  // interior angle) beyond the boundary (its segments next to the point). The area-sampled edge cuts a
  // sharp corner by about 0.2 px / sin(half angle); a tip rounded with a radius
  // above about 1 px reaches further and is left as it is (docs/length.md).
  double corner_max_rounding_px = 0.5;
};

// The boundary of contour (an 8-connected outer trace, pixel centres, either
// orientation) refined to the half-contrast edge in gray (CV_8UC1 or
// CV_16UC1, the frame the contour was segmented from, same coordinates).
// Along each point's outward normal (the contour's tangent over
// +-tangent_half_window points turned outwards) the profile is sampled from
// -inside_px to +outside_px; the inner level is the profile's maximum up to
// the pixel centre plus one step, the background the mean of its two
// outermost samples, and the edge is the first crossing of their mean going
// outwards from the maximum, linearly interpolated between samples. A point
// whose profile has too little contrast (min_relative_contrast), or no crossing, stays at
// its pixel centre. Then convex corners are restored (restore_corners).
// Returns one point per contour point, in image pixels.
// Throws std::invalid_argument for an empty contour, a frame of another
// type, or parameters out of range.
std::vector<cv::Point2d> refine_boundary_to_edge(const cv::Mat& gray, ContourView contour,
                                                 const SubpixelEdgeParams& params = SubpixelEdgeParams{});

// Restores the convex corners of a refined boundary (in place; run by
// refine_boundary_to_edge when params.restore_corners): where the lines
// fitted to corner_side_points points on either side of a point (leaving
// corner_gap_points out next to it) turn by at least corner_min_turn_deg, each
// side is straight (its near and far halves turn by at most
// corner_max_side_turn_share of that), and the lines meet
// outside the boundary within corner_max_shift_px of the point and within
// corner_max_rounding_px / sin(half the interior angle) beyond the boundary (a
// sharp corner, not a round tip), the point of that run nearest to where its lines meet is moved
// there. A round end
// (any radius) fails the straightness test: its sides turn a third as much as
// the lines between them.
void restore_corners(std::vector<cv::Point2d>& edge, const SubpixelEdgeParams& params);

}  // namespace rice
