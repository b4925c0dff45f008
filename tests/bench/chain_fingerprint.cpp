// chain_fingerprint: every measurement the library chain makes on a folder of
// frames, printed in full precision, so that two builds of the library can be
// compared (docs/performance.md, "Same measurements"). The chain is what the
// elements run with their defaults: segment_frame (SMOOTHHYBRIDHIST),
// extract_objects with the default areas at the frame's scale, detect_single
// with the limits learned from the flow (ricesingles limits=learned), and
// measure_kernel with the sub-pixel boundary (ricelength) at a uniform scale.
//
// Usage: chain_fingerprint DIR PIXELS_PER_MM [--sixteen-bit]  (reads DIR/frame_*.png
// in name order; --sixteen-bit measures each frame times 16, as CV_16UC1)
// Per frame: a line with the binary image's foreground count and a hash of it;
// per object: its flag, area, centroid, single decision with rough length and
// width, and for singles the measures and a sum over the refined boundary.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "calib/calibration.h"
#include "length/kernel_measure.h"
#include "length/subpixel_edge.h"
#include "segment/post_filters.h"
#include "segment/segmenter.h"
#include "singles/lwc.h"
#include "singles/singles_limits.h"

int main(int argc, char** argv) {
  const bool sixteen_bit = argc == 4 && std::string(argv[3]) == "--sixteen-bit";
  if ((argc != 3 && !sixteen_bit) || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "Usage: chain_fingerprint DIR PIXELS_PER_MM [--sixteen-bit]\n"
                         "Prints every measurement of the library chain on DIR/frame_*.png (docs/performance.md).\n");
    return argc == 2 ? 0 : 2;
  }
  const double pixels_per_mm = std::atof(argv[2]);
  if (!(pixels_per_mm > 0)) {
    std::fprintf(stderr, "chain_fingerprint: PIXELS_PER_MM must be > 0, got '%s'\n", argv[2]);
    return 2;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(argv[1])) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "chain_fingerprint: no frame_*.png in %s\n", argv[1]);
    return 1;
  }
  const rice::Calibration calibration = rice::Calibration::uniform(pixels_per_mm);
  const rice::SegmentParams segment_params;
  const rice::PostFilterParams filter_params =
      rice::post_filter_params_in_px(rice::PostFilterAreasMm2{}, calibration.pixel_area_mm2(cv::Point2d(0, 0)));
  const rice::LwcParams fixed_limits;
  rice::SinglesLimitsEstimator limits;
  const rice::KernelMeasureParams measure_params;
  rice::BorderedBinary bordered;  // as ricesegment: traced where it lies
  for (const auto& file : files) {
    cv::Mat gray = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    if (!gray.empty() && sixteen_bit) gray.convertTo(gray, CV_16U, 16.0);
    if (gray.empty()) {
      std::fprintf(stderr, "chain_fingerprint: cannot read %s\n", file.c_str());
      return 1;
    }
    cv::Mat& binary = bordered.frame(gray.size());
    rice::segment_frame(gray, segment_params, binary);
    uint64_t hash = 1469598103934665603ull;  // FNV-1a over the binary image
    for (int y = 0; y < binary.rows; ++y) {
      const uint8_t* row = binary.ptr<uint8_t>(y);
      for (int x = 0; x < binary.cols; ++x) hash = (hash ^ row[x]) * 1099511628211ull;
    }
    std::printf("frame %s foreground %d hash %016" PRIx64 "\n", file.filename().c_str(), cv::countNonZero(binary),
                hash);
    const rice::LwcParams lwc = limits.lwc_params(fixed_limits);
    for (const rice::SegmentedObject& o : rice::extract_objects(bordered, filter_params)) {
      std::printf("object flag %d area %.17g centroid %.17g %.17g points %zu", static_cast<int>(o.flag), o.area_px,
                  o.centroid_px.x, o.centroid_px.y, o.contour.size());
      if (o.flag == rice::SegmentFlag::kept) {
        const rice::LwcResult r = rice::detect_single(o.contour, lwc, pixels_per_mm);
        if (r.corner_count == 0) limits.add(r.length_mm, r.width_mm);
        std::printf(" single %d corners %d coverage %.17g rough %.17g %.17g", r.single, r.corner_count,
                    r.max_corner_coverage, r.length_mm, r.width_mm);
        if (r.single) {
          const rice::KernelMeasure m = rice::measure_kernel(gray, o.contour, o.area_px, measure_params, calibration);
          const std::vector<cv::Point2d> edge = rice::refine_boundary_to_edge(gray, o.contour, measure_params.edge);
          double sx = 0, sy = 0;
          for (const cv::Point2d& p : edge) {
            sx += p.x;
            sy += p.y;
          }
          std::printf(" length %.17g width %.17g area %.17g perimeter %.17g ends %.17g %.17g %.17g %.17g edge %.17g %.17g",
                      m.length_mm, m.width_mm, m.area_mm2, m.perimeter_mm, m.length_end0.x, m.length_end0.y,
                      m.length_end1.x, m.length_end1.y, sx, sy);
        }
      }
      std::printf("\n");
    }
  }
  return 0;
}
