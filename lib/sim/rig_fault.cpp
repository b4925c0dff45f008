#include "rig_fault.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rice::sim {

namespace {
struct FaultName {
  RigFault fault;
  const char* name;
};
constexpr FaultName kNames[] = {{RigFault::none, "none"},
                                {RigFault::glass_dirt, "glass-dirt"},
                                {RigFault::defocus, "defocus"},
                                {RigFault::dim_light, "dim-light"},
                                {RigFault::dense_feed, "dense-feed"},
                                {RigFault::stopped_feed, "stopped-feed"},
                                {RigFault::dropped_frames, "dropped-frames"}};
}  // namespace

const char* to_string(RigFault fault) {
  for (const FaultName& n : kNames)
    if (n.fault == fault) return n.name;
  return "unknown";
}

RigFault rig_fault_from_string(const std::string& name) {
  for (const FaultName& n : kNames)
    if (name == n.name) return n.fault;
  std::string known;
  for (const FaultName& n : kNames) known += std::string(known.empty() ? "" : ", ") + n.name;
  throw std::invalid_argument("unknown rig fault \"" + name + "\" (known: " + known + ")");
}

void validate(const RigFaultParams& p) {
  if (p.end_frame <= p.start_frame) throw std::invalid_argument("RigFaultParams.end_frame must be > start_frame");
  if (p.dirt_spots < 1 || p.dirt_spots > 100) throw std::invalid_argument("RigFaultParams.dirt_spots must be in [1, 100]");
  if (!(p.dirt_diameter_mm > 0.0 && p.dirt_diameter_mm <= 10.0))
    throw std::invalid_argument("RigFaultParams.dirt_diameter_mm must be in (0, 10]");
  if (!(p.dirt_level >= 0.0 && p.dirt_level <= 255.0))
    throw std::invalid_argument("RigFaultParams.dirt_level must be in [0, 255]");
  if (!(p.defocus_sigma_px > 0.0 && p.defocus_sigma_px <= 20.0))
    throw std::invalid_argument("RigFaultParams.defocus_sigma_px must be in (0, 20]");
  if (!(p.light_scale >= 0.0 && p.light_scale <= 2.0))
    throw std::invalid_argument("RigFaultParams.light_scale must be in [0, 2]");
  if (!(p.feed_scale >= 0.0 && p.feed_scale <= 20.0))
    throw std::invalid_argument("RigFaultParams.feed_scale must be in [0, 20]");
  if (p.drop_every < 1) throw std::invalid_argument("RigFaultParams.drop_every must be >= 1");
}

bool fault_active(const RigFaultParams& p, uint64_t frame_index) {
  return p.fault != RigFault::none && frame_index >= p.start_frame && frame_index < p.end_frame;
}

RigFaultState rig_fault_state(const RigFaultParams& p, uint64_t frame_index, cv::Size frame_size,
                              double pixels_per_mm) {
  RigFaultState s;
  if (!fault_active(p, frame_index)) return s;
  switch (p.fault) {
    case RigFault::glass_dirt: {
      std::mt19937_64 rng(p.dirt_seed);
      const double margin = std::min(2.0 * pixels_per_mm, 0.25 * std::min(frame_size.width, frame_size.height));
      std::uniform_real_distribution<double> x(margin, frame_size.width - margin), y(margin, frame_size.height - margin);
      for (int i = 0; i < p.dirt_spots; ++i) {
        const double cx = x(rng);
        const double cy = y(rng);
        s.dirt.push_back({{cx, cy}, 0.5 * p.dirt_diameter_mm * pixels_per_mm});
      }
      s.dirt_level = p.dirt_level;
      break;
    }
    case RigFault::defocus: s.blur_sigma_px = p.defocus_sigma_px; break;
    case RigFault::dim_light: s.light_scale = p.light_scale; break;
    case RigFault::dense_feed: s.feed_scale = p.feed_scale; break;
    case RigFault::stopped_feed: s.feed_scale = 0.0; break;
    case RigFault::dropped_frames:
    case RigFault::none: break;
  }
  return s;
}

bool frame_dropped(const RigFaultParams& p, uint64_t frame_index) {
  return p.fault == RigFault::dropped_frames && fault_active(p, frame_index) &&
         (frame_index - p.start_frame) % p.drop_every == 0;
}

}  // namespace rice::sim
