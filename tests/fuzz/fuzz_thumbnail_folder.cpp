// libFuzzer target: a thumbnail folder (rice-train, rice-labels and
// rice-visibility read them; lib/io/thumbnail_folder.h) holding one
// thumbnail, read, traced (thumbnail_contour) and turned into the shape
// features rice-train computes from it.
#include <filesystem>

#include "fuzz_image_input.h"
#include "fuzz_support.h"
#include "io/thumbnail_folder.h"
#include "shape/shape_features.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string dir = rice_fuzz::work_dir() + "/thumbnails";
  std::filesystem::create_directories(dir + "/single");
  const std::string path = dir + "/single/f000012_o0003.png";
  rice_fuzz::write_image_input(path, data, size);
  RICE_FUZZ_EXPECT_CLEAR_ERROR(path, {
    for (const rice::LabelledThumbnail& t : rice::read_thumbnail_folder(dir)) {
      const rice::Contour c = rice::thumbnail_contour(t.mask);
      std::vector<cv::Point2d> mm;
      for (const cv::Point& p : c) mm.emplace_back(p.x / 12.0, p.y / 12.0);
      rice::ShapeFeatureSpec spec;
      try {
        rice::compute_shape_feature(mm, spec);
      } catch (const std::invalid_argument&) {
        // A contour too small for the feature: rice-train skips it with a message.
      }
    }
  });
  return 0;
}
