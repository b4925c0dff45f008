#include <gtest/gtest.h>

#include <cmath>

#include "koklu_test_photos.h"
#include "sim/kernel_cut.h"
#include "core/math_constants.h"

namespace {

using rice::sim::BreakType;
using rice::sim::CutParams;
using rice::sim::CutSpec;

using rice::kPi;

rice::sim::PhotoKernel ellipse_kernel() {
  std::string reason;
  return *rice::sim::extract_kernel(ellipse_photo(80.0, 25.0, 20.0), {}, reason);
}

TEST(KernelCut, StraightCutThroughTheMiddleLeavesHalfTheEllipse) {
  const auto parent = ellipse_kernel();
  CutSpec spec;
  spec.fraction = 0.5;
  const cv::Mat piece = rice::sim::cut_mask(parent.mask, parent.truth, spec);
  const auto truth = rice::sim::measure_mask(piece);
  EXPECT_NEAR(truth.area_px, 0.5 * kPi * 80.0 * 25.0, 0.01 * kPi * 80.0 * 25.0);
  // Half ellipse (a = 80, b = 25) cut across its major axis: the longest chord
  // runs from a cut corner (0, -b) to the rim point with sin t = b^2 / (a^2 - b^2),
  // d^2 = a^2 cos^2 t + b^2 (1 + sin t)^2 = 84.22^2 (worked by hand).
  EXPECT_NEAR(truth.length_px, 84.22, 0.6);
}

TEST(KernelCut, TheTruthOutlineKeepsTheBreaksCorners) {
  // The same half ellipse: the cut meets the rim at right angles in (0, +-b),
  // the Feret ends of 84.22 px (above). The blurred piece mask's outline
  // rounds those corners; the cut outline keeps them.
  const auto parent = ellipse_kernel();
  CutSpec spec;
  spec.fraction = 0.5;
  const auto kept = rice::sim::kept_side(parent.truth, spec);
  const auto outline = rice::sim::cut_outline(parent.mask, kept, rice::sim::KernelPhotoParams{}.outline_blur_sigma_px);
  const auto truth = rice::sim::measure_outline(outline);
  EXPECT_NEAR(truth.length_px, 84.22, 0.15);
  EXPECT_NEAR(truth.area_px, 0.5 * kPi * 80.0 * 25.0, 0.005 * kPi * 80.0 * 25.0);
  const auto rounded = rice::sim::measure_mask(rice::sim::cut_mask(parent.mask, parent.truth, spec));
  EXPECT_LT(rounded.length_px, truth.length_px);  // the blur cuts the corners
  // Every outline point lies on the kept side or on it within the sampling (1/2 photo px).
  std::vector<cv::Point2f> side(kept.begin(), kept.end());
  for (const auto& p : outline) EXPECT_GT(cv::pointPolygonTest(side, cv::Point2f(p), true), -0.5);
}

TEST(KernelCut, RandomCutsStayBetweenAQuarterAndThreeQuartersOfTheParent) {
  std::mt19937_64 rng(5);
  const auto photos = rice::sim::load_kernel_photos(koklu_test_dir());
  const CutParams params;
  int types[3] = {0, 0, 0};
  for (int i = 0; i < 300; ++i) {
    const auto& parent = photos.kernels[static_cast<size_t>(i) % photos.kernels.size()];
    const auto cut = rice::sim::cut_kernel(parent, params, rng);
    types[static_cast<int>(cut.spec.type)]++;
    EXPECT_GE(cut.spec.fraction, 0.25);
    EXPECT_LE(cut.spec.fraction, 0.75);
    EXPECT_LE(std::fabs(cut.spec.slant_rad), 35.0 * kPi / 180.0 + 1e-12);
    EXPECT_EQ(cut.parent_length_px, parent.truth.length_px);
    // The kept piece holds the axis from its end to the cut (minus the outline's rounding).
    EXPECT_GE(cut.truth.length_px, cut.spec.fraction * parent.truth.length_px - 1.0) << parent.file;
    EXPECT_LT(cut.truth.length_px, 0.75 * parent.truth.length_px) << parent.file;
    EXPECT_LT(cut.truth.area_px, parent.truth.area_px);
  }
  for (int t = 0; t < 3; ++t) EXPECT_GT(types[t], 60) << rice::sim::to_string(static_cast<BreakType>(t));
}

TEST(KernelCut, SameRandomStateGivesTheSamePiece) {
  const auto parent = ellipse_kernel();
  std::mt19937_64 a(11), b(11);
  for (int i = 0; i < 10; ++i) {
    const auto x = rice::sim::cut_kernel(parent, {}, a);
    const auto y = rice::sim::cut_kernel(parent, {}, b);
    EXPECT_EQ(cv::countNonZero(x.mask != y.mask), 0);
    EXPECT_EQ(x.truth.length_px, y.truth.length_px);
  }
}

TEST(KernelCut, InvalidParamsThrow) {
  CutParams p;
  p.min_fraction = 0.8;
  std::mt19937_64 rng(1);
  EXPECT_THROW(rice::sim::cut_kernel(ellipse_kernel(), p, rng), std::invalid_argument);
}

}  // namespace
