#include "eval_segment_scenes.h"

namespace rice_eval::segment_eval {

// Dust layers: the means make the background means of Table 3.6 (3, 17, 24
// grey levels); the thesis gives no spread, ours is about 40 % of the mean,
// correlated over 2 px (eval_scenes.h).
std::vector<Background> backgrounds() {
  return {{"Teflon flat", 112, 3, 33.7, {}},
          {"Teflon 1x dust", 117, 17, 6.9, {{14.0, 6.0}}},
          {"Teflon 2x dust", 119, 24, 4.9, {{14.0, 6.0}, {7.0, 3.0}}}};
}

// Formation centres of Exp. 3.7: the 3x3 formation (240 px across plus a
// kernel) moved over the field, from the centre to the far right and the corners.
std::vector<std::pair<const char*, cv::Point2d>> positions() {
  return {{"centre", {680, 512}},        {"centre right", {920, 512}}, {"far right", {1170, 512}},
          {"centre left", {440, 512}},   {"far left", {190, 512}},     {"top centre", {680, 190}},
          {"bottom centre", {680, 834}}, {"top right", {1170, 190}},   {"bottom left", {190, 834}},
          {"bottom right", {1170, 834}}};
}

std::vector<cv::Point2d> field_centres() {
  std::vector<cv::Point2d> centres;
  for (double y : {166.0, 512.0, 858.0}) {
    for (double x : {166.0, 509.0, 851.0, 1194.0}) centres.emplace_back(x, y);
  }
  return centres;
}

rice::EvalSceneSpec position_spec(const SegmentEvalSettings& s, double falloff, cv::Point2d centre, cv::Point2d jitter,
                                  uint64_t noise_seed, const std::vector<cv::Point2d>& centres, double spacing_px) {
  rice::EvalSceneSpec spec;
  spec.illumination_falloff = falloff;
  spec.formation_centre = centre;
  spec.formation_centres = centres;
  spec.spacing_px = spacing_px;
  spec.rim_level = s.rim_level;
  spec.jitter_px = jitter;
  spec.noise_seed = noise_seed;
  return spec;
}

}  // namespace rice_eval::segment_eval
