// libFuzzer target: the calibration file (ricecalib calibration-file=,
// lib/calib/calibration_file.h), read, then used as ricecalib and ricelength
// use it (points to mm, the local scale) over the frame it was fitted for.
#include <cmath>

#include "calib/calibration_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rice_fuzz::write_input("calibration.yaml", data, size);
  RICE_FUZZ_EXPECT_CLEAR_ERROR(path, {
    const rice::Calibration c = rice::read_calibration_file(path);
    const double w = c.image_size().width > 0 ? c.image_size().width : 1360;
    const double h = c.image_size().height > 0 ? c.image_size().height : 1024;
    volatile double sum = 0.0;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j) {
        const cv::Point2d px(w * i / 4.0, h * j / 4.0);
        const cv::Point2d mm = c.to_mm(px);
        sum = sum + mm.x + mm.y + c.pixels_per_mm_at(px);
      }
    rice::FiguresOfMerit figures;
    rice::read_calibration_figures(path, figures);
  });
  return 0;
}
