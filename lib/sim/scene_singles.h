// The single kernels of a scene's frames as the default chain finds them
// (ricesegment's SMOOTHHYBRIDHIST and post filters at the frame's scale,
// ricesingles' LWC with limits learned from the flow, ricelength's default
// length), each matched to the scene's truth kernel: the labelled training
// and test sets of the shape model on the real-kernel scene, in the chain's
// own scale (rice-train --kernels, rice-eval real-shape).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "../core/object.h"
#include "../singles/singles_limits.h"
#include "chute_sim.h"

namespace rice::sim {

struct SceneSingle {
  double length_mm = 0.0;               // measured as ricelength does (ROTATINGCALIPERS, sub-pixel boundary)
  double width_mm = 0.0;                // measured as ricelength does
  std::vector<cv::Point2d> contour_mm;  // the object's contour in mm (contour_in_mm), what riceclassify uses
  bool truth_broken = false;            // the truth kernel's broken (standards' definition)
  int variety = -1;                     // the truth kernel's variety (real-kernel scene), -1 in the synthetic one
  double truth_length_mm = 0.0;
};

// An object of a frame that LWC detects as single, measured as ricelength
// does, with the truth kernel it holds.
struct DetectedSingle {
  Contour contour;          // image pixels
  cv::Point2d centroid_px;  // the object's
  double length_mm = 0.0;   // measured as ricelength does (ROTATINGCALIPERS, sub-pixel boundary)
  double width_mm = 0.0;
  int truth = -1;           // index into SimFrame::kernels of the one truth centroid inside; -1: none or several
};

// Keeps the learned LWC limits across frames, as ricesingles limits=learned
// does: each frame is judged with the limits learned from the frames before.
class SceneSinglesCollector {
 public:
  // Throws std::invalid_argument unless pixels_per_mm > 0.
  explicit SceneSinglesCollector(double pixels_per_mm);
  // The objects of `frame` that LWC detects as single and that hold exactly
  // one truth centroid, that kernel single in the truth (touching nothing,
  // inside the frame). Detected singles that are not truth singles (touching
  // pairs LWC missed, dust) are left out: a label is only known for the others.
  std::vector<SceneSingle> collect(const SimFrame& frame);
  // Every object of `frame` that LWC detects as single (truth singles or
  // not), for what the chain sees of the flow (p(v|l), rice-visibility
  // --kernels). collect() is these, kept where they hold one truth single.
  std::vector<DetectedSingle> detect(const SimFrame& frame);
  // Detected singles of the frames so far that were left out as not truth singles.
  long left_out() const { return left_out_; }
  // The learned limits' estimator (its state after the frames so far).
  const SinglesLimitsEstimator& limits() const { return limits_; }

 private:
  double pixels_per_mm_;
  SinglesLimitsEstimator limits_;
  long left_out_ = 0;
};

}  // namespace rice::sim
