// Chute simulator: GRAY8 frames of a sparse flow of rice kernels on a dark
// background, as the dark-field strobe set-up sees them, with ground truth.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "lens_model.h"
#include "rig_fault.h"

namespace rice::sim {

class ChuteFrame;

struct SimParams {
  int width = 1360;                    // §3.3.3: 1360x1024 sensor
  int height = 1024;
  double pixels_per_mm = 12.0;         // §4.2: 99 px for 8.2 mm
  double broken_fraction = 0.10;       // share of kernels that are broken, by count
  double coverage = 0.05;              // share of the frame area covered by kernels (§4.4: 4.2 % at 250 kg/h)
  double head_length_mm = 6.6;         // mean head-kernel length (US long grain, Table 4.6)
  double head_length_sd_mm = 0.25;
  double head_width_mm = 2.0;
  double head_width_sd_mm = 0.1;
  double broken_min_fraction = 0.25;   // broken fragments: 1/4 ...
  double broken_max_fraction = 0.75;   // ... to 3/4 of the nominal head length (strictly below)
  double illumination_gradient = 0.3;  // relative fall-off of light from the centre to the corners
  double dust = 1.0;                   // dust specks per 10,000 background pixels
  double noise = 2.0;                  // sensor noise, grey-level standard deviation
  int background_level = 14;           // dark background grey level
  int kernel_level = 185;              // kernel body grey level at full illumination
  int rim_level = 235;                 // brighter rim grey level at full illumination
  int supersample = 4;                 // anti-aliasing: rendered at this factor and area-averaged
  bool render_truth_mask = false;      // also produce the truth foreground mask
  // §4.3 tumbling: this share of kernels is tilted out of the glass plane by
  // a tilt uniform in [0, max_tilt_deg] and seen foreshortened along its
  // length by cos(tilt) (the thesis's first prototype: 2 %). 0: every kernel
  // lies flat (and the random sequence is that of a simulator without tumbling).
  double tumbling_fraction = 0.0;
  double max_tilt_deg = 90.0;
  // Optional camera model (lens_model.h). Without one (focal_px = 0, the default) the frames are exactly
  // those of a simulator without lens support, seed for seed. With one, kernels are placed in mm on the
  // chute plane and their outlines mapped through the lens (distortion, tilt) before rasterising; the
  // truth's length, width and area stay those on the plane, centroid_px is the distorted image position.
  // lens.pixels_per_mm is ignored: pixels_per_mm above is the scale at the principal point.
  LensParams lens;
};

enum class TruthStatus { single, touching, edge };
const char* to_string(TruthStatus status);

struct KernelTruth {
  int id = 0;                 // unique within the simulator run
  double length_mm = 0.0;     // longest caliper (Feret) length of the outline
  double width_mm = 0.0;      // caliper width perpendicular to the length
  double area_mm2 = 0.0;      // area of the outline
  bool broken = false;        // a fragment (length < broken_max_fraction * head_length_mm)
  TruthStatus status = TruthStatus::single;  // single and complete, touching another, or cut by the edge
  cv::Point2d centroid_px;    // centroid of the outline in image pixels
  double angle_rad = 0.0;     // orientation of the length axis
                              // (image coordinates, from +x towards +y, in [0, pi))
  double tilt_rad = 0.0;      // tumbling (§4.3): tilt out of the glass plane, 0 = flat. The outline seen is
                              // foreshortened by cos(tilt) along the kernel's axis; length_mm, width_mm,
                              // area_mm2 and angle_rad stay those of the kernel lying flat.
  int variety = -1;           // real-kernel scene (real_kernel_scene.h): index of the photo's variety; -1 here
  double parent_length_mm = 0.0;  // real-kernel scene: a broken piece's parent length; 0 when not broken
  int break_type = -1;  // real-kernel scene: a cut piece's break, static_cast<int>(BreakType) of kernel_cut.h; -1 uncut
};

struct SimFrame {
  uint64_t index = 0;
  cv::Mat image;                    // CV_8UC1 width x height
  cv::Mat truth_mask;               // CV_8UC1, 255 where pixel coverage >= 0.5; empty unless asked for
  std::vector<KernelTruth> kernels; // every kernel at least partly in view
};

// Deterministic per seed: the same (params, seed) gives the same frames.
class ChuteSimulator {
 public:
  // Throws std::invalid_argument naming the offending parameter.
  ChuteSimulator(const SimParams& params, uint64_t seed);
  SimFrame next_frame();
  const SimParams& params() const { return params_; }
  // The rig fault to play on the frames that follow (rig_fault.h): feed and
  // light scales, blur, dirt. The default state leaves the frames, and the
  // random sequence, those of a simulator without faults.
  void set_fault_state(const RigFaultState& state) { fault_ = state; }

 private:
  SimParams params_;
  std::mt19937_64 rng_;
  std::shared_ptr<const LensModel> lens_;  // null: no lens
  cv::Rect2d placement_mm_;                // with a lens: where kernel centres are placed on the plane
  uint64_t frame_index_ = 0;
  int next_kernel_id_ = 0;
  std::shared_ptr<ChuteFrame> frame_;  // lighting, background, dust, noise (chute_frame.h)
  double kernel_density_px_ = 0.0;  // kernel centres per pixel of the placement area
  cv::Mat fine_scratch_;  // CV_8U supersampled mask of one kernel, kept between frames
  RigFaultState fault_;
};

// Validates params, throwing std::invalid_argument with the field name.
void validate(const SimParams& params);

}  // namespace rice::sim
