// Faults of the rig that the self-checks (lib/health) must catch, as the
// simulator plays them: dirt stuck on the glass, a lens out of focus, a
// dimming strobe, a feed too dense to find single kernels, a feed that stops,
// and frames the camera drops. A fault runs from start_frame up to (not
// including) end_frame, in the camera's frame count (dropped frames count).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

enum class RigFault { none, glass_dirt, defocus, dim_light, dense_feed, stopped_feed, dropped_frames };

const char* to_string(RigFault fault);
// Throws std::invalid_argument naming the known faults.
RigFault rig_fault_from_string(const std::string& name);

struct RigFaultParams {
  RigFault fault = RigFault::none;
  uint64_t start_frame = 0;
  uint64_t end_frame = std::numeric_limits<uint64_t>::max();  // exclusive; max: to the end of the stream
  // glass_dirt: spots stuck on the glass, bright as dark-field light scattered by dirt.
  int dirt_spots = 3;
  double dirt_diameter_mm = 0.8;  // a speck of bran or a dried smear; under the dust limit (0.69 mm^2) at 0.8 mm
  double dirt_level = 160.0;      // grey level at full illumination
  uint64_t dirt_seed = 7;         // where the spots are (fixed for a run)
  // defocus: the image blurred by a Gaussian of this sigma (pixels) before the sensor noise.
  double defocus_sigma_px = 1.5;
  // dim_light: the kernels' light scaled by this factor (a strobe losing output).
  double light_scale = 0.7;
  // dense_feed: the kernel density scaled by this factor (8: 5 % coverage becomes about 34 %; the
  // thesis's 650 kg/h gave 10 %, §4.4).
  double feed_scale = 8.0;
  // dropped_frames: every drop_every-th frame of the fault is not delivered.
  uint64_t drop_every = 4;
};

// Throws std::invalid_argument naming the offending field.
void validate(const RigFaultParams& params);

struct DirtSpot {
  cv::Point2d centre_px;
  double radius_px = 0.0;
};

// What the simulator changes on one frame.
struct RigFaultState {
  double feed_scale = 1.0;   // multiplies the kernel density (0: no kernels)
  double light_scale = 1.0;  // multiplies the kernels' light
  double blur_sigma_px = 0.0;
  double dirt_level = 0.0;
  std::vector<DirtSpot> dirt;  // empty: clean glass
};

bool fault_active(const RigFaultParams& params, uint64_t frame_index);

// The state for frame_index of a frame_size frame at pixels_per_mm. The dirt
// spots lie at least 2 mm from the border (fixed by dirt_seed).
RigFaultState rig_fault_state(const RigFaultParams& params, uint64_t frame_index, cv::Size frame_size,
                              double pixels_per_mm);

// dropped_frames: true for the frames the camera loses.
bool frame_dropped(const RigFaultParams& params, uint64_t frame_index);

}  // namespace rice::sim
