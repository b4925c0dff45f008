// LSE and SLSE: the Lattice of Scale Estimates of §3.1.2 and its Gaussian-
// smoothed version of §3.1.3.
//
// Reading of the thesis. §3.1.2 measures a length between two image points g
// and h by snapping each to its nearest control point and scaling |g - h| by
// the ratio of the world to the image distance of those control points
// (eq. 3.1, 3.2): the scale comes from the lattice, locally, in each
// direction ("we calculate a set of scale factors in two directions,
// horizontal and vertical, between all points in the pattern", Figure 3.7).
// The chain needs a point map (contours are calibrated point by point,
// §3.0.1), so here the lattice of scale estimates is kept at each control
// point c as its local first-order map: the image vectors to the next column
// and the next row (central differences of the neighbours: the horizontal and
// vertical scale estimates with their directions, so any target rotation
// works), inverted into a 2x2 mm-per-px matrix A_c. A point p near c maps to
//     W_c + A_c (p - u_c)      (the first-order map of the snapped point)
// and, so that the map is continuous ("interpolating the lattice"), p is
// mapped by the bilinear blend of that prediction from the four control points
// of the lattice cell around p (weights from p's lattice coordinates). With
// interpolate = false the map is the thesis's literal snapping: the
// prediction from the nearest control point only.
// SLSE (§3.1.3) smooths the scale estimates (the two image vectors of every
// control point) over the lattice with a rotationally symmetric Gaussian of a
// fixed kernel size and sigma, the kernel reduced at the lattice border and at
// missing points (the weights renormalised over the points present: "so as
// to not include any influence of the null elements"). The smoothing acts on
// the scale factors, not the image, and not on the control point positions.
#pragma once

#include <unordered_map>
#include <vector>

#include "calibration.h"
#include "calibration_target.h"

namespace rice {

struct LatticeNode {
  cv::Point2i lattice;
  cv::Point2d image_px;     // u_c: the control point
  cv::Point2d world_mm;     // W_c
  cv::Point2d col_step_px;  // image vector to the next column (+1, 0) (smoothed
                            // for SLSE)
  cv::Point2d row_step_px;  // image vector to the next row (0, +1)
};

struct LatticeScaleParams {
  bool smoothed = false;    // false: LSE (§3.1.2), true: SLSE (§3.1.3)
  int kernel_size = 7;      // §3.1.3: "such as 7-by-7" (Figure 3.8 uses 5 x 5)
  double sigma = 2.0;       // §3.1.3 / Figure 3.8: strength 2
  bool interpolate = true;  // blend the four cell corners (false: the nearest
                            // control point only)
};

class LatticeScaleModel final : public PlaneModel {
 public:
  // From the nodes (a calibration file): their steps are used as given (already
  // smoothed for SLSE). Throws std::invalid_argument on fewer than 4 nodes,
  // duplicate lattice indices, a non-positive pitch or a degenerate step.
  LatticeScaleModel(std::vector<LatticeNode> nodes, double pitch_mm, const LatticeScaleParams& params);
  // Throws std::invalid_argument with fewer than 4 control points, an even or <
  // 3 kernel size or sigma <= 0.
  static LatticeScaleModel fit(const TargetDetection& detection, const LatticeScaleParams& params);

  CalibrationMethod method() const override {
    return params_.smoothed ? CalibrationMethod::slse : CalibrationMethod::lse;
  }
  cv::Point2d to_mm(cv::Point2d px) const override;

  const std::vector<LatticeNode>& nodes() const { return nodes_; }
  double pitch_mm() const { return pitch_mm_; }
  const LatticeScaleParams& params() const { return params_; }

 private:
  cv::Point2d predict(size_t node, cv::Point2d px) const;  // W_c + A_c (p - u_c)
  cv::Point2d lattice_offset(size_t node,
                             cv::Point2d px) const;  // A_c (p - u_c) / pitch
  size_t nearest(cv::Point2d px) const;

  std::vector<LatticeNode> nodes_;
  std::vector<cv::Matx22d> mm_per_px_;
  double pitch_mm_;
  LatticeScaleParams params_;
  std::unordered_map<long long, size_t> by_lattice_;
  // Nearest-node lookup: nodes bucketed on a square grid of cell_px.
  double cell_px_ = 1.0;
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

}  // namespace rice
