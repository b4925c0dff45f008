// Helpers for the calibration tests: synthetic control points through a known
// mapping, and rendered target images through the simulator's lens model.
#pragma once

#include <functional>

#include "calib/calibration_target.h"
#include "sim/lens_model.h"
#include "sim/target_render.h"

namespace calib_test {

// A complete lattice of columns x rows control points centred on node (0, 0);
// world = lattice * pitch, image = to_px(world).
inline rice::TargetDetection
synthetic_detection(const std::function<cv::Point2d(cv::Point2d)> &to_px,
                    int columns, int rows, double pitch_mm,
                    cv::Size image_size) {
  rice::TargetDetection d;
  d.image_size = image_size;
  d.pitch_mm = pitch_mm;
  d.columns = columns;
  d.rows = rows;
  for (int j = -rows / 2; j < rows - rows / 2; ++j)
    for (int i = -columns / 2; i < columns - columns / 2; ++i) {
      const cv::Point2d w(i * pitch_mm, j * pitch_mm);
      d.points.push_back({to_px(w), {i, j}, w, 80.0});
    }
  d.dots_found = static_cast<int>(d.points.size());
  return d;
}

// The "8mm" lens preset at 12 px/mm, its focal length scaled to an image of
// width px so that the distortion over the field is that of the full 1360 px
// frame.
inline rice::sim::LensParams lens_8mm_for(int width) {
  rice::sim::LensParams lens = rice::sim::lens_preset("8mm", 12.0);
  lens.focal_px *= width / 1360.0;
  lens.principal_point_offset_px *= width / 1360.0;
  return lens;
}

inline rice::sim::RenderedTarget render(int width, int height,
                                        const rice::sim::LensParams &lens,
                                        double rotation_deg = 0,
                                        cv::Point2d offset_mm = {0, 0},
                                        uint64_t seed = 1) {
  rice::sim::TargetRenderParams p;
  p.width = width;
  p.height = height;
  p.lens = lens;
  p.rotation_deg = rotation_deg;
  p.offset_mm = offset_mm;
  return rice::sim::render_target(p, seed);
}

} // namespace calib_test
