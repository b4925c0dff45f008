// Detection of the dot-grid calibration target of §3.1.1: control points (the
// centre of mass of each dot) and their lattice indices.
//
// Steps: threshold (Otsu on the image; the polarity is found from the
// background, the majority: dark dots on the white Mylar of §3.1.1 by
// default, bright dots on a dark field work too), connected components, the
// dust filter (< 65 px, §3.1.1) and the border filter (§3.1.1), a shape filter
// (dots are round and of one size), then the lattice: grown from the dot
// nearest the image centre, predicting each neighbour with the local
// neighbour vectors measured on the nodes already indexed (so a rotation of
// any angle, an offset, missing dots and 8 mm lens distortion are followed).
// World coordinates are the exact lattice: lattice * pitch_mm (§3.1.1).
#pragma once

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rice {

enum class DotPolarity { automatic, dark, bright };

struct TargetParams {
  double pitch_mm = 2.0;                          // §3.1.1: 2 mm centre to centre (Edmund 58508)
  double dot_diameter_mm = 1.0;                   // §3.1.1: 1 mm circles
  int dust_area_px = 65;                          // §3.1.1: objects below 65 px are dust
  DotPolarity polarity = DotPolarity::automatic;  // automatic: the background is
                                                  // the majority of pixels
  // The measured dot diameter / pitch must be within this factor of
  // dot_diameter_mm / pitch_mm (otherwise: a target of another pitch). Not in
  // the thesis.
  double ratio_tolerance = 0.2;
  // Round dots: the minor / major axis ratio of a dot's moment ellipse must be
  // at least this, and its area within [1/2, 2] times the median dot area
  // (drops rice, fibres, merged dots). Not in the thesis.
  double min_axis_ratio = 0.6;
  // A dot whose area differs by more than this share from the median area of
  // its (up to 8) lattice neighbours is dropped: dust merged into it would move
  // its centre of mass. Not in the thesis.
  double max_area_deviation = 0.05;
  // A neighbour is accepted within this share of the local pitch of its
  // predicted position.
  double search_radius_share = 0.3;
  // The target must fill the view (§3.1.1: "a complete matrix of points ...
  // visible"): the convex hull of the control points must cover at least this
  // share of the image, ...
  double min_field_share = 0.6;
  // ... at least this share of the round dots must be on the lattice, ...
  double min_lattice_share = 0.9;
  // ... and the lattice at least this many columns and rows (12 mm pairs need 7
  // in a line).
  int min_lines = 7;
};

struct ControlPoint {
  cv::Point2d image_px;  // centre of mass of the dot's pixels (pixel centres at
                         // integers)
  cv::Point2i lattice;   // (column, row) on the target, the dot nearest the image
                         // centre is (0, 0)
  cv::Point2d world_mm;  // lattice * pitch_mm: the exact lattice (§3.1.1)
  double area_px = 0.0;
};

struct TargetDetection {
  std::vector<ControlPoint> points;
  cv::Size image_size;
  double pitch_mm = 2.0;
  bool dark_dots = true;        // the polarity found (or configured)
  int blobs = 0;                // connected components of the dot polarity
  int dots_found = 0;           // blobs kept as dots (after the dust, border and shape filters)
  int dots_dropped_dust = 0;    // below dust_area_px
  int dots_dropped_border = 0;  // touching the image border
  int dots_dropped_shape = 0;   // not round, far from the median dot size, or
                                // unlike its lattice neighbours
  int dots_off_lattice = 0;     // round dots the lattice did not reach
  int columns = 0;              // extent of the lattice indices
  int rows = 0;
  double pitch_px_estimate = 0.0;         // median neighbour distance
  double dot_diameter_px_estimate = 0.0;  // median equivalent diameter of the dots
  double field_share = 0.0;               // convex hull of the control points / image area
  std::string summary() const;            // one line: what was found
};

// The target was not found; what() says what was found instead (dots, lattice).
class TargetNotFound : public std::runtime_error {
 public:
  TargetNotFound(const std::string& what, TargetDetection partial)
      : std::runtime_error(what), partial_(std::move(partial)) {}
  const TargetDetection& partial() const { return partial_; }

 private:
  TargetDetection partial_;
};

// gray: CV_8UC1 or CV_16UC1. Throws std::invalid_argument on another type or
// on invalid params, TargetNotFound when no complete target is in view.
TargetDetection detect_target(const cv::Mat& gray, const TargetParams& params = {});

// A lattice position as one hashable number (column in the high 32 bits).
long long lattice_key(cv::Point2i lattice);

}  // namespace rice
