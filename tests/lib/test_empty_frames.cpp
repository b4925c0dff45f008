// Empty and sparse chute frames through the default segmentation and the post
// filters (docs/segmentation.md, "Empty frames"): a stopped feed's frames of
// background noise, dust and fall-off keep no object; a thin feed's frames
// keep every single kernel and nothing else. The expected values are the
// simulator's truth: no kernel at all, or the kernels it placed.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "segment/post_filters.h"
#include "segment/segmenter.h"
#include "sim/chute_sim.h"

namespace {

using rice::SegmentFlag;
using rice::SegmentMethod;
using rice::SegmentParams;

enum class Depth { eight, scaled16, dithered16 };

// The frame as the segmenter gets it: 8 bits; a Mono12 camera's 16-bit word
// holding the 8-bit levels times 16 (every 16th count occupied); or the same
// with the 16 counts between filled by uniform dither (a 12-bit sensor's own
// fine noise: every count occupied, the tile histograms four times sparser).
cv::Mat at_depth(const cv::Mat& gray8, Depth depth, cv::RNG& rng) {
  if (depth == Depth::eight) return gray8;
  cv::Mat out;
  gray8.convertTo(out, CV_16U, 16.0);
  if (depth == Depth::dithered16) {
    cv::Mat dither(out.size(), CV_16U);
    rng.fill(dither, cv::RNG::UNIFORM, 0, 16);
    out += dither;
  }
  return out;
}

const char* name(Depth depth) {
  return depth == Depth::eight ? "8-bit" : depth == Depth::scaled16 ? "16-bit (x16)" : "16-bit (x16 + dither)";
}

// 320 x 240 at 12 px/mm: tiles of 40 x 30 px, where one speck of dust (up to
// 30 px at grey 30 to 90) makes a second histogram peak (3 eta N = 7.2 px).
rice::sim::SimParams chute(double coverage, double fall_off) {
  rice::sim::SimParams sp;
  sp.width = 320;
  sp.height = 240;
  sp.coverage = coverage;
  sp.illumination_gradient = fall_off;
  return sp;
}

std::vector<rice::SegmentedObject> kept_objects(const cv::Mat& gray, SegmentMethod method) {
  SegmentParams p;
  p.method = method;
  cv::Mat binary;
  rice::segment_frame(gray, p, binary);
  std::vector<rice::SegmentedObject> kept;
  for (rice::SegmentedObject& o : rice::extract_objects(binary, rice::PostFilterParams{})) {
    if (o.flag == SegmentFlag::kept) kept.push_back(std::move(o));
  }
  return kept;
}

bool contains(const rice::SegmentedObject& o, cv::Point2d p) {
  return cv::pointPolygonTest(o.contour, cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)), false) >= 0;
}

// Before the contrast-to-noise test (foreground_threshold) these frames kept
// 182 objects in 1,000 (fall-off 0.3, 8 bits), 955 (dithered 16 bits), and
// whole frames of noise: a tile with a faint speck was split by Otsu through
// its background noise and that threshold spread over the frame.
// Left out: naive and globalhist, whose one threshold for the frame splits its
// noise once a speck makes a tile hold foreground (421 and 416 kept objects in
// 300 frames at fall-off 0.3; docs/segmentation.md, "Empty frames"); the local
// methods (Niblack's rule marks noise by design, and both are slow); and log,
// whose fixed threshold of 0.25 bins/px^2 marks dithered 16-bit noise.
TEST(EmptyFrames, NoiseDustAndFallOffKeepNoObject) {
  for (const SegmentMethod method : {SegmentMethod::smoothhybridhist, SegmentMethod::hybridhist, SegmentMethod::minerror,
                                     SegmentMethod::canny}) {
    for (const double fall_off : {0.0, 0.3, 0.9}) {
      for (const Depth depth : {Depth::eight, Depth::scaled16, Depth::dithered16}) {
        rice::sim::ChuteSimulator sim(chute(0.0, fall_off), 5);
        cv::RNG rng(9);
        size_t kept = 0;
        for (int f = 0; f < 150; ++f) {
          const rice::sim::SimFrame frame = sim.next_frame();
          ASSERT_TRUE(frame.kernels.empty());
          kept += kept_objects(at_depth(frame.image, depth, rng), method).size();
        }
        EXPECT_EQ(kept, 0u) << rice::to_string(method) << ", fall-off " << fall_off << ", " << name(depth);
      }
    }
  }
}

// A thin feed (1 % coverage: about one kernel in two frames): every single
// kernel in the truth is inside a kept object, and every kept object holds a
// truth kernel's centroid (none is junk).
TEST(SparseFrames, EverySingleKernelIsKeptAndNothingElse) {
  for (const double fall_off : {0.3, 0.9}) {
    for (const Depth depth : {Depth::eight, Depth::dithered16}) {
      rice::sim::ChuteSimulator sim(chute(0.01, fall_off), 6);
      cv::RNG rng(10);
      size_t singles = 0, found = 0, junk = 0;
      for (int f = 0; f < 150; ++f) {
        const rice::sim::SimFrame frame = sim.next_frame();
        const std::vector<rice::SegmentedObject> kept =
            kept_objects(at_depth(frame.image, depth, rng), SegmentMethod::smoothhybridhist);
        for (const rice::sim::KernelTruth& k : frame.kernels) {
          if (k.status != rice::sim::TruthStatus::single) continue;
          ++singles;
          for (const rice::SegmentedObject& o : kept) {
            if (contains(o, k.centroid_px)) {
              ++found;
              break;
            }
          }
        }
        for (const rice::SegmentedObject& o : kept) {
          bool holds_kernel = false;
          for (const rice::sim::KernelTruth& k : frame.kernels) holds_kernel = holds_kernel || contains(o, k.centroid_px);
          junk += !holds_kernel;
        }
      }
      const std::string where = "fall-off " + std::to_string(fall_off) + ", " + name(depth);
      ASSERT_GT(singles, 30u) << where;
      EXPECT_EQ(found, singles) << where;
      EXPECT_EQ(junk, 0u) << where;
    }
  }
}

}  // namespace
