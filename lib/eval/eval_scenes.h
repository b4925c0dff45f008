// Test scenes of the segmentation experiments of §3.3.3, with ground truth:
// a formation of the same kernels, rendered on a background of a chosen
// quality (Experiment 3.6: clean, one or two layers of dust) at a chosen
// place in a field with illumination fall-off (Experiment 3.7).
//
// The kernels are the simulator's outline model (rice::sim::head_outline and
// broken_outline); the rendering is our own, not ChuteSimulator's, because
// the experiments need the same kernels at set places and a textured
// background, which the simulator's random flow does not give. It follows the
// simulator's image model: each pixel's kernel coverage c from a 4x
// supersampled polygon, pixel = background (1 - c) + c x kernel light
// (brighter rim over 0.15 mm, falling off with the illumination) + sensor
// noise; the truth mask is c >= 0.5.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace rice {

// One layer of dust on the background plate: a texture of mean grey level
// `mean` and standard deviation `sd` (correlated over about 2 px, the size of
// the flour specks), non-negative.
struct DustLayer {
  double mean = 0.0;
  double sd = 0.0;
};

struct EvalSceneSpec {
  cv::Size frame{1360, 1024};              // §3.3.3 sensor
  cv::Point2d formation_centre{680, 512};  // px, centre of the 3x3 formation
  // When not empty, the formation is drawn once about each of these centres
  // instead (a field of kernels lit differently in one frame, as in a chute);
  // formation_centre is then unused.
  std::vector<cv::Point2d> formation_centres;
  double spacing_px = 120.0;               // between kernel centres in the formation
  cv::Point2d jitter_px{0, 0};             // sub-pixel shift of the whole formation
  // Light on the kernels falls off as 1 - falloff * r^2, r = 1 at the corners;
  // the background (stray light) takes half of the fall-off, as in the simulator.
  double illumination_falloff = 0.5;
  double background_level = 14.0;      // clean plate, grey level at full light
  std::vector<DustLayer> dust_layers;  // added to the plate, one texture each
  uint64_t dust_seed = 1;              // the plate: same seed, same dust
  double kernel_level = 185.0;         // body grey level at full light (simulator default)
  double rim_level = 235.0;            // rim grey level at full light (simulator default)
  // When > 0, the kernel light is scaled so that the truth pixels average
  // this grey level (Table 3.6's foreground means), rim and fall-off kept.
  double foreground_mean = 0.0;
  double noise_sd = 2.0;  // sensor noise, grey levels
  uint64_t noise_seed = 1;
};

struct EvalScene {
  cv::Mat image;                      // CV_8UC1
  cv::Mat truth_mask;                 // CV_8UC1, 255 where coverage >= 0.5
  std::vector<cv::Rect> kernel_rois;  // per kernel: its polygon's bbox grown by 8 px
  double foreground_mean = 0.0;       // measured: mean of image over truth pixels
  double background_mean = 0.0;       // measured: mean of image over the other pixels
};

// `count` kernel outlines in pixels, centred on their centroids and turned
// to random angles: head kernels (length 6.6 +- 0.25 mm, width 2.0 +- 0.1 mm,
// the simulator's US long grain), every fourth one broken to 0.45 to 0.7 of
// its length. Deterministic per seed. Throws std::invalid_argument for
// count < 1 or pixels_per_mm <= 0.
std::vector<std::vector<cv::Point2d>> make_eval_kernels(int count, double pixels_per_mm, uint64_t seed);

// Renders up to nine kernels in a 3x3 formation (kernel i at row i / 3,
// column i % 3, the middle one at formation_centre + jitter), or that
// formation about each of formation_centres; kernel_rois follow the drawing
// order (formation by formation). Throws std::invalid_argument for an invalid
// spec (frame at least 16x16, levels in [0, 255], falloff in [0, 1], sd >= 0,
// 1 to 9 kernels), a kernel not inside the frame, or a kernel within
// another's region of interest.
EvalScene render_eval_scene(const std::vector<std::vector<cv::Point2d>>& kernels_px, const EvalSceneSpec& spec);

}  // namespace rice
