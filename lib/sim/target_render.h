// Images of the dot-grid calibration target of §3.1.1 (dark 1 mm dots at 2 mm
// pitch printed on white Mylar, lit from below the glass) seen through a
// LensModel. Each dot's outline is mapped through the lens and rasterised by
// supersampling (not an image warp), so the dot centres are known exactly.
//
// Coordinates: image positions have pixel centres at integers (as
// rice::Calibration); the plane origin is under the principal point.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "lens_model.h"

namespace rice::sim {

struct TargetRenderParams {
  int width = 1360;  // §3.3.3 sensor
  int height = 1024;
  LensParams lens;                  // default: no distortion at 12 px/mm
  double pitch_mm = 2.0;            // §3.1.1: 2 mm centre to centre
  double dot_diameter_mm = 1.0;     // §3.1.1: 1 mm circles
  double rotation_deg = 0.0;        // rotation of the target's rows from the image x axis
  cv::Point2d offset_mm{0.0, 0.0};  // plane position of lattice node (0, 0)
  // Printed extent of the lattice, centred on node (0, 0); 0 = larger than the
  // view (the Edmund target of §3.1.1 has 75 x 75 dots, 150 mm: larger than the
  // 113 mm view).
  cv::Size2d target_size_mm{0.0, 0.0};
  int missing_dots = 0;                // dots left out at random (a printing defect, a dirty target)
  std::vector<cv::Point2i> missing;    // and these lattice nodes
  double dust = 0.0;                   // dark dust specks of 3..40 px per 10,000 pixels
  double noise = 2.0;                  // grey-level standard deviation (8-bit units)
  int background_level = 215;          // white Mylar at full illumination
  int dot_level = 35;                  // printed dots
  double illumination_gradient = 0.2;  // relative fall-off of the light from the centre to the corners
  int supersample = 4;
  int bit_depth = 8;      // 8 (CV_8UC1) or 16 (CV_16UC1, full range)
  int dot_vertices = 64;  // vertices of each dot's outline polygon
};

struct TargetDotTruth {
  cv::Point2i lattice;    // node index (column, row) in the target's frame
  cv::Point2d plane_mm;   // centre on the chute plane
  cv::Point2d image_px;   // the lens's image of the centre
  bool complete = false;  // the whole dot is inside the frame
};

struct RenderedTarget {
  cv::Mat image;                     // CV_8UC1 or CV_16UC1
  std::vector<TargetDotTruth> dots;  // every dot drawn, at least partly in view
};

// Throws std::invalid_argument naming the offending field. Deterministic per
// seed.
RenderedTarget render_target(const TargetRenderParams& params, uint64_t seed);

}  // namespace rice::sim
