#include "classify/shape_model.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "shape_test_kernels.h"

using namespace rice;
using shape_test::kernel_outline;

namespace {

const std::vector<ShapeFeatureSpec> kFeatures = {{ShapeFeature::ccdc, 16}, {ShapeFeature::ch, 16}, {ShapeFeature::vel, 16}};

// 20 whole and 20 broken kernels of varied size, elongation and orientation.
ShapeModel trained(int k = 3) {
  std::vector<LabelledVectors> spaces(kFeatures.size());
  for (int i = 0; i < 40; ++i) {
    const bool broken = i % 2 == 0;
    const double a = 3.0 + 0.03 * (i % 7), b = 1.0 + 0.02 * (i % 5), angle = 0.37 * i;
    const auto outline = kernel_outline(a, b, broken ? 0.2 + 0.02 * (i % 9) : 2.0, angle);
    for (size_t f = 0; f < kFeatures.size(); ++f)
      spaces[f].add(compute_shape_feature(outline, kFeatures[f]), broken ? 0 : 1);
  }
  KnnModelParams p;
  p.k = k;
  return train_shape_model({"broken", "head"}, "broken", kFeatures, spaces, p);
}

}  // namespace

TEST(ShapeModel, TellsCutKernelsFromWholeOnes) {
  const ShapeModel m = trained();
  EXPECT_EQ(m.broken_class, 0);
  EXPECT_EQ(m.k(), 3);
  for (double angle : {0.1, 1.3, 2.9}) {
    const Posterior whole = shape_posterior(m, kernel_outline(3.1, 1.05, 2.0, angle), KnnEstimator::prop);
    const Posterior cut = shape_posterior(m, kernel_outline(3.1, 1.05, 0.3, angle), KnnEstimator::prop);
    EXPECT_LT(whole[0], 0.5) << angle;
    EXPECT_GT(cut[0], 0.5) << angle;
    EXPECT_NEAR(whole[0] + whole[1], 1.0, 1e-12);
  }
}

TEST(ShapeModel, EveryEstimatorGivesAProperPosterior) {
  const ShapeModel m = trained();
  for (KnnEstimator e : all_knn_estimators()) {
    const Posterior p = shape_posterior(m, kernel_outline(3.2, 1.0, 0.5, 0.4), e);
    EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12) << to_string(e);
    EXPECT_GT(p[0], 0.0);
    EXPECT_GT(p[1], 0.0);
  }
}

TEST(ShapeModel, RefusesAnUnknownBrokenLabelAndMismatchedSpaces) {
  std::vector<LabelledVectors> spaces(1);
  for (int i = 0; i < 6; ++i) spaces[0].add(compute_shape_feature(kernel_outline(3, 1, i % 2 ? 2.0 : 0.3, i), kFeatures[0]), i % 2);
  EXPECT_THROW(train_shape_model({"broken", "head"}, "cracked", {kFeatures[0]}, spaces, {}), std::invalid_argument);
  EXPECT_THROW(train_shape_model({"broken", "head"}, "broken", kFeatures, spaces, {}), std::invalid_argument);
  ShapeModel m = trained();
  m.features[1].size = 8;
  EXPECT_THROW(validate(m), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// The acceptance on simulated kernels (sharp broken ends): a flow
// whose fragments reach 0.8 of the head length has a shoulder of fragments
// above tau = 4.95 mm that the length rule calls head. Trained on one
// simulated flow (labels: the simulator's truth) and tested on another, the
// cascade's by-count broken % must be nearer the truth than the length rule's.
#include "classify/cascade_rule.h"
#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "shape/signature_start.h"
#include "sim/chute_sim.h"
#include "singles/lwc.h"

namespace {
struct Single {
  double length_mm;
  std::vector<cv::Point2d> contour_mm;
  bool broken;
};
std::vector<Single> simulated_singles(uint64_t seed, int frames) {
  sim::SimParams p;
  p.broken_fraction = 0.3;
  p.broken_min_fraction = 0.65;
  p.broken_max_fraction = 0.8;
  sim::ChuteSimulator s(p, seed);
  std::vector<Single> out;
  cv::Mat binary;
  for (int f = 0; f < frames; ++f) {
    const sim::SimFrame frame = s.next_frame();
    segment_smooth_hybrid_hist(frame.image, SmoothHybridHistParams{}, binary);
    for (const SegmentedObject& o : extract_objects(binary, PostFilterParams{})) {
      if (o.flag != SegmentFlag::kept || !detect_single(o.contour, LwcParams{}, 12.0).single) continue;
      for (const auto& k : frame.kernels)
        if (k.status == sim::TruthStatus::single && cv::norm(k.centroid_px - o.centroid_px) < 3.0)
          out.push_back({measure_kernel(o.contour, o.area_px, KernelMeasureParams{}).length_mm,
                         contour_in_mm(o.contour, 12.0), k.broken});
    }
  }
  return out;
}
}  // namespace

TEST(ShapeModel, OnSimulatedSharpFragmentsTheCascadeBeatsTheLengthRuleAtAShoulder) {
  std::vector<LabelledVectors> spaces(kFeatures.size());
  for (const Single& s : simulated_singles(11, 12))
    for (size_t f = 0; f < kFeatures.size(); ++f)
      spaces[f].add(compute_shape_feature(s.contour_mm, kFeatures[f]), s.broken ? 0 : 1);
  for (auto& s : spaces) s.num_classes = 2;
  const ShapeModel m = train_shape_model({"broken", "head"}, "broken", kFeatures, spaces, KnnModelParams{});
  CascadeParams c;  // tau 4.95 mm, shape from 2.0 mm below to 0.5 mm above it
  int truth = 0, by_length = 0, by_cascade = 0, n = 0, above_tau = 0;
  for (const Single& s : simulated_singles(12, 12)) {
    const bool length_broken = classify_by_length(s.length_mm, c.length) == GrainClass::broken;
    const bool cascade_broken =
        needs_shape(ClassifyMethod::cascade, s.length_mm, c)
            ? classify_by_posterior(shape_posterior(m, s.contour_mm, KnnEstimator::prop)[0]) == GrainClass::broken
            : length_broken;
    truth += s.broken;
    by_length += length_broken;
    by_cascade += cascade_broken;
    above_tau += s.broken && !length_broken;
    ++n;
  }
  ASSERT_GT(n, 300);
  ASSERT_GT(above_tau, 20);  // the shoulder is there
  EXPECT_LT(std::abs(by_cascade - truth), std::abs(by_length - truth))
      << "truth " << truth << ", length " << by_length << ", cascade " << by_cascade << " of " << n;
}

// Row r of every space is contours[r]'s feature vector with labels[r], as compute_shape_feature gives it.
TEST(ShapeModel, FeatureSpacesHoldOneRowPerContour) {
  const std::vector<std::vector<cv::Point2d>> contours = {
      kernel_outline(3.0, 1.0, 2.0, 0.2), kernel_outline(3.0, 1.0, 0.3, 1.1), kernel_outline(2.0, 1.4, 2.0, 2.5)};
  const std::vector<LabelledVectors> spaces = shape_feature_spaces(contours, {1, 0, 1}, kFeatures, 2);
  ASSERT_EQ(spaces.size(), kFeatures.size());
  for (size_t f = 0; f < kFeatures.size(); ++f) {
    ASSERT_EQ(spaces[f].size(), 3u);
    EXPECT_EQ(spaces[f].dim, 16);
    EXPECT_EQ(spaces[f].num_classes, 2);
    EXPECT_EQ(spaces[f].labels, (std::vector<int>{1, 0, 1}));
    for (size_t r = 0; r < contours.size(); ++r) {
      const std::vector<double> expected = compute_shape_feature(contours[r], kFeatures[f]);
      for (int d = 0; d < 16; ++d) EXPECT_FLOAT_EQ(spaces[f].row(r)[d], static_cast<float>(expected[d]));
    }
  }
  // The spaces train a model that tells the cut one (row 1) from the whole ones.
  KnnModelParams one;
  one.k = 1;
  const ShapeModel m = train_shape_model({"broken", "head"}, "broken", kFeatures, spaces, one);
  EXPECT_GT(shape_posterior(m, kernel_outline(3.0, 1.0, 0.3, 1.1), KnnEstimator::prop)[0], 0.5);
}

TEST(ShapeModel, FeatureSpacesRefuseMismatchedLabelsAndNameTheBadRow) {
  const std::vector<std::vector<cv::Point2d>> contours = {kernel_outline(3.0, 1.0, 2.0, 0.2), {{0.0, 0.0}, {1.0, 0.0}}};
  EXPECT_THROW(shape_feature_spaces(contours, {1}, kFeatures, 2), std::invalid_argument);
  EXPECT_THROW(shape_feature_spaces({contours[0]}, {2}, kFeatures, 2), std::invalid_argument);
  EXPECT_THROW(shape_feature_spaces({contours[0]}, {0}, {}, 2), std::invalid_argument);
  try {
    shape_feature_spaces(contours, {1, 0}, kFeatures, 2);
    FAIL() << "a two-point contour was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 1"), std::string::npos) << e.what();
  }
}
