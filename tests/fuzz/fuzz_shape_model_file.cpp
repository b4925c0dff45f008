// libFuzzer target: the shape model file (riceclassify model-file=,
// lib/classify/shape_model_file.h), read, then asked for the posterior of a
// kernel as riceclassify asks it.
#include <cmath>

#include "classify/shape_model_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rice_fuzz::write_input("shape-model.yaml", data, size);
  RICE_FUZZ_EXPECT_CLEAR_ERROR(path, {
    const rice::ShapeModel m = rice::load_shape_model(path);
    // An ellipse of 6.6 x 2 mm, the kernel riceclassify sees most.
    std::vector<cv::Point2d> contour;
    for (int i = 0; i < 64; ++i) {
      const double t = 2.0 * M_PI * i / 64.0;
      contour.emplace_back(3.3 * std::cos(t), 1.0 * std::sin(t));
    }
    for (rice::KnnEstimator e : {rice::KnnEstimator::prop, rice::KnnEstimator::wprop}) {
      try {
        rice::shape_posterior(m, contour, e);
      } catch (const std::invalid_argument&) {
        // An estimator the model cannot answer: riceclassify refuses it at start.
      }
    }
  });
  return 0;
}
