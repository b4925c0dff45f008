// rice-eval segment: the scenes of its experiments. Exp. 3.6's backgrounds,
// Exp. 3.7's positions of the formation, and the full field (the formation at
// twelve places of one frame), as specs for rice::render_eval_scene.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "eval_segment_settings.h"
#include "eval/eval_scenes.h"

namespace rice_eval::segment_eval {

// Table 3.6: the thesis's foreground and background means.
struct Background {
  const char* name;
  double thesis_foreground;
  double thesis_background;
  double thesis_ratio;
  std::vector<rice::DustLayer> dust;
};

// Exp. 3.6: the clean plate and one and two layers of dust (Table 3.6).
std::vector<Background> backgrounds();

// Exp. 3.7: the formation's centres over the field, named as in Table B.2.
std::vector<std::pair<const char*, cv::Point2d>> positions();

// The full field: a 4 x 3 grid of formation centres over the 1360 x 1024
// frame, for a formation whose kernels are kFieldSpacingPx apart.
std::vector<cv::Point2d> field_centres();
constexpr double kFieldSpacingPx = 110.0;

// An Exp. 3.7 scene: the clean plate, the settings' rim, the given fall-off,
// the formation about centre (or about each of centres when not empty).
rice::EvalSceneSpec position_spec(const SegmentEvalSettings& s, double falloff, cv::Point2d centre, cv::Point2d jitter,
                                  uint64_t noise_seed, const std::vector<cv::Point2d>& centres = {},
                                  double spacing_px = 120.0);

}  // namespace rice_eval::segment_eval
