// The frame around the kernels of a simulated chute: the strobe's light
// fall-off, the dark background with dust, sensor noise, and the composition
// of kernels each rendered on its own region of interest, with the touching
// and frame-edge tests of their footprints. Shared by the synthetic scene
// (chute_sim.h) and the real-kernel scene (real_kernel_scene.h).
#pragma once

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "chute_sim.h"
#include "rig_fault.h"

namespace rice::sim {

// One kernel drawn on its own region of interest (which may extend beyond the
// frame): the share of each pixel it covers, and its light premultiplied by
// that share, before the illumination fall-off.
struct RenderedKernel {
  cv::Rect roi;       // in image pixels
  cv::Mat coverage;   // CV_32F, roi size
  cv::Mat light;      // CV_32F, roi size
  cv::Mat footprint;  // CV_8U, roi size: 255 where coverage >= 0.5 inside the frame
  cv::Rect in_frame;  // roi clipped to the frame, in image pixels
};

// Clips kernel.roi to a frame of frame_size and fills kernel.footprint from
// kernel.coverage. False (footprint left empty) when none of the kernel's
// coverage is in view.
bool place_in_frame(RenderedKernel& kernel, const cv::Size& frame_size);

// True when the kernel's footprint reaches the frame's outermost rows or columns.
bool footprint_on_frame_border(const RenderedKernel& kernel, const cv::Size& frame_size);

// Touching: a footprint 8-connected to another's, i.e. overlapping it once
// dilated by 3x3. One flag per kernel.
std::vector<bool> touching_kernels(const std::vector<RenderedKernel>& kernels);

// The lighting, background, dust and noise of SimParams (width, height,
// illumination_gradient, background_level, dust, noise, supersample,
// render_truth_mask); the kernel shape fields are not used.
class ChuteFrame {
 public:
  explicit ChuteFrame(const SimParams& params);
  // Composites kernels (where they overlap the brighter wins), draws the dust
  // and the noise from rng, and writes frame.image (and frame.truth_mask when
  // asked for). fault (optional): dirt spots lit like the kernels on the
  // glass, and a blur of the optics before the sensor noise (rig_fault.h).
  void compose(const std::vector<RenderedKernel>& kernels, std::mt19937_64& rng, SimFrame& frame,
               const RigFaultState* fault = nullptr);

 private:
  SimParams params_;
  cv::Mat kernel_illumination_;  // CV_32F: light fall-off on the kernels
  cv::Mat background_;           // CV_32F: background grey level with its fall-off
  // Work buffers kept between frames: fresh ones cost page faults.
  cv::Mat fine_scratch_;      // CV_8U supersampled mask of one speck
  cv::Mat coverage_frame_;    // CV_32F kernel coverage of the frame
  cv::Mat light_frame_;       // CV_32F kernel light of the frame
  cv::Mat background_frame_;  // CV_32F background with dust
  cv::Mat noise_frame_;       // CV_32F sensor noise
  cv::Mat optics_frame_;      // CV_32F image before the noise, when a fault blurs it
};

}  // namespace rice::sim
