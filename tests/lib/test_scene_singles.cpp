#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "koklu_test_photos.h"
#include "sim/real_kernel_scene.h"
#include "sim/scene_singles.h"

namespace {

using rice::sim::RealKernelScene;
using rice::sim::RealSceneParams;
using rice::sim::SceneSingle;
using rice::sim::SceneSinglesCollector;

std::shared_ptr<const rice::sim::KernelPhotoSet> test_photos() {
  static const auto photos =
      std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(koklu_test_dir()));
  return photos;
}

// The six Jasmine test photos (5.1-5.6 mm) and, as "JasmineLong", three of
// the longer "Jasmine" kernels (tests/data/koklu-jasmine-long: 6.97, 7.50 and
// 7.62 mm), so that a blend can give the longer kind the share it has in the
// 500 photos of the set.
std::shared_ptr<const rice::sim::KernelPhotoSet> jasmine_two_kinds() {
  rice::sim::KernelPhotoSet set = rice::sim::load_kernel_photos(koklu_test_dir() + "/Jasmine");
  const rice::sim::KernelPhotoSet longer = rice::sim::load_kernel_photos(koklu_test_dir() + "-jasmine-long/Jasmine");
  EXPECT_EQ(set.kernels.size(), 6u);
  EXPECT_EQ(longer.kernels.size(), 3u);
  set.varieties = {"Jasmine", "JasmineLong"};
  for (rice::sim::PhotoKernel k : longer.kernels) {
    k.variety = 1;
    set.kernels.push_back(std::move(k));
  }
  return std::make_shared<const rice::sim::KernelPhotoSet>(std::move(set));
}

RealSceneParams scene_of(const std::string& blend) {
  RealSceneParams p;
  p.frame.pixels_per_mm = 12.0;
  p.frame.width = 600;  // 50 x 40 mm
  p.frame.height = 480;
  p.frame.coverage = 0.05;
  p.frame.broken_fraction = 0.4;
  p.blend = blend;
  return p;
}

// The chain's singles of one variety's scene, each labelled by its own truth kernel: the measured length agrees
// with the truth length (docs/real-kernels.md: mean errors -0.02 to -0.05 mm, sd below 0.02 mm), the variety is
// the only one of the lot, broken matches the standards' definition against the scene's head length, and the
// contour in mm spans the measured length.
TEST(SceneSingles, EachSingleCarriesItsOwnTruthKernel) {
  RealKernelScene scene(test_photos(), scene_of("Basmati:1"), 5);
  const int basmati = static_cast<int>(std::find(scene.varieties().begin(), scene.varieties().end(), "Basmati") -
                                       scene.varieties().begin());
  const double tau = 0.75 * scene.variety_head_length_mm()[static_cast<size_t>(basmati)];
  SceneSinglesCollector collector(12.0);
  size_t n = 0, broken = 0;
  for (int f = 0; f < 8; ++f)
    for (const SceneSingle& s : collector.collect(scene.next_frame())) {
      ++n;
      broken += s.truth_broken;
      EXPECT_EQ(s.variety, basmati);
      EXPECT_NEAR(s.length_mm, s.truth_length_mm, 0.2);
      EXPECT_EQ(s.truth_broken, s.truth_length_mm < tau);
      double extent = 0.0;
      for (const cv::Point2d& a : s.contour_mm)
        for (const cv::Point2d& b : s.contour_mm) extent = std::max(extent, cv::norm(a - b));
      EXPECT_NEAR(extent, s.length_mm, 0.25);  // pixel-centre contour vs sub-pixel length: within 3 px
      EXPECT_GT(s.width_mm, 1.2);              // Basmati: 1.84 mm median, its pieces as wide
      EXPECT_LT(s.width_mm, 2.6);
    }
  // About 2,000 mm² x 0.05 / 11.2 mm² (a Basmati kernel) = 9 kernels a frame, 72 in 8 frames; touching pairs and
  // kernels cut by the frame's edge are left out, but not more than 60 % at this coverage.
  EXPECT_GT(n, 28u);
  // 40 % of the kernels cut, each into one piece: about 40 % of the singles broken.
  EXPECT_GT(broken, n / 5);
  EXPECT_LT(broken, 3 * n / 5);
}

// In a blend each single names its own variety: Karacadag's are short and bold, Basmati's long and slender.
TEST(SceneSingles, VarietiesOfABlendAreTold) {
  RealKernelScene scene(test_photos(), scene_of("Basmati:0.5,Karacadag:0.5"), 6);
  const auto index = [&](const char* v) {
    return static_cast<int>(std::find(scene.varieties().begin(), scene.varieties().end(), v) -
                            scene.varieties().begin());
  };
  SceneSinglesCollector collector(12.0);
  size_t seen[2] = {0, 0};
  for (int f = 0; f < 8; ++f)
    for (const SceneSingle& s : collector.collect(scene.next_frame())) {
      ASSERT_TRUE(s.variety == index("Basmati") || s.variety == index("Karacadag")) << s.variety;
      const bool bold = s.variety == index("Karacadag");
      ++seen[bold];
      if (s.truth_broken) continue;
      EXPECT_GT(s.length_mm, 3.5);
      if (bold) {
        EXPECT_LT(s.length_mm / s.width_mm, 2.2);  // Karacadag: 1.57 (docs/real-kernels.md)
      } else {
        EXPECT_GT(s.length_mm / s.width_mm, 3.0);  // Basmati: 4.1
      }
    }
  EXPECT_GT(seen[0], 20u);
  EXPECT_GT(seen[1], 20u);
}

// detect() gives every object LWC calls single, with the one truth kernel it
// holds; collect() is those whose kernel is a truth single. Two collectors fed
// the same frames keep the same learned limits, so the two lists match object
// for object: the same lengths, and what collect() leaves out is what detect()
// gives with no truth kernel, several, or a kernel the truth calls touching or
// cut by the edge.
TEST(SceneSingles, DetectGivesEveryDetectedSingleAndCollectKeepsTheTruthSingles) {
  RealKernelScene scene(test_photos(), scene_of("Basmati:0.5,Karacadag:0.5"), 7);
  SceneSinglesCollector collecting(12.0), detecting(12.0);
  size_t detected = 0, collected = 0, not_truth_single = 0;
  for (int f = 0; f < 8; ++f) {
    const rice::sim::SimFrame frame = scene.next_frame();
    const std::vector<SceneSingle> kept = collecting.collect(frame);
    const std::vector<rice::sim::DetectedSingle> all = detecting.detect(frame);
    size_t next = 0;
    for (const rice::sim::DetectedSingle& d : all) {
      ASSERT_GE(d.truth, -1);
      ASSERT_LT(d.truth, static_cast<int>(frame.kernels.size()));
      const bool truth_single =
          d.truth >= 0 && frame.kernels[static_cast<size_t>(d.truth)].status == rice::sim::TruthStatus::single;
      if (!truth_single) {
        ++not_truth_single;
        continue;
      }
      ASSERT_LT(next, kept.size());
      EXPECT_DOUBLE_EQ(kept[next].length_mm, d.length_mm);
      EXPECT_DOUBLE_EQ(kept[next].truth_length_mm, frame.kernels[static_cast<size_t>(d.truth)].length_mm);
      ++next;
    }
    EXPECT_EQ(next, kept.size());
    detected += all.size();
    collected += kept.size();
  }
  EXPECT_EQ(detected, collected + not_truth_single);
  EXPECT_EQ(static_cast<long>(not_truth_single), collecting.left_out());
  EXPECT_GT(collected, 20u);
}

TEST(SceneSingles, RejectsANonPositiveScale) {
  EXPECT_THROW(SceneSinglesCollector(0.0), std::invalid_argument);
  EXPECT_THROW(SceneSinglesCollector(std::nan("")), std::invalid_argument);
}

}  // namespace

// A lot whose whole kernels have two lengths, as the Koklu "Jasmine" photos
// (15-20 % of them longer, 7-8.3 mm, the rest about 5.6 mm), at the issue's
// 12 px/mm and 250 kg/h (coverage 0.042) with 10 % broken, through the
// chain's singles detection with learned limits: once learned (200
// corner-free objects), the length and width limits in every frame are those
// of the longer, wider kernels (over 1.24 x 7.0 and 1.35 x 2.3 mm), so the
// longer kernels are found single as often as the others, and recall and
// precision reach the aims (0.98, 0.995). The first design (the 90th
// percentile's mode in a [0.8, 1.25] window) took the shorter kernels' mode
// here (a limit of about 6.8 mm) and rejected the longer ones, as it did on
// the 500 photos (recall 0.88, docs/real-kernels.md).
TEST(SceneSingles, ALotWithTwoKernelLengthsKeepsTheLongerKernelsSingle) {
  RealSceneParams p;
  p.frame.pixels_per_mm = 12.0;
  p.frame.coverage = 0.042;
  p.frame.broken_fraction = 0.1;
  p.blend = "Jasmine:0.85,JasmineLong:0.15";
  RealKernelScene scene(jasmine_two_kinds(), p, 17);
  SceneSinglesCollector collector(12.0);
  constexpr double kLong = 6.5;  // mm: between the two kinds (under 5.7 and over 6.9 mm)
  long in_view = 0, in_view_long = 0, found = 0, found_long = 0, learned_frames = 0;
  for (int f = 0; f < 40; ++f) {
    const rice::sim::SimFrame frame = scene.next_frame();
    if (collector.limits().learned()) {
      ++learned_frames;
      const rice::SinglesLimits l = collector.limits().limits(rice::LwcParams{});
      EXPECT_GT(l.max_length_mm, 1.24 * 7.0) << f;
      EXPECT_LT(l.max_length_mm, 2.0 * 5.1) << f;  // an end-to-end pair of the shorter kernels stays too long
      EXPECT_GT(l.max_width_mm, 1.35 * 2.3) << f;
      EXPECT_LT(l.max_width_mm, 2.0 * 1.87) << f;  // and a side-by-side pair (median width 1.87 mm) too wide
    }
    for (const rice::sim::KernelTruth& k : frame.kernels) {
      if (k.status != rice::sim::TruthStatus::single) continue;
      ++in_view;
      in_view_long += k.length_mm > kLong;
    }
    for (const SceneSingle& s : collector.collect(frame)) {
      ++found;
      found_long += s.truth_length_mm > kLong;
    }
  }
  EXPECT_GT(learned_frames, 30);
  // About 35 truth singles a frame (docs/real-kernels.md): 1,400 in 40 frames, 15 % of the whole ones long.
  ASSERT_GT(in_view, 1000);
  ASSERT_GT(in_view_long, 120);
  EXPECT_GE(double(found) / in_view, 0.98);
  EXPECT_GE(double(found_long) / in_view_long, 0.98);
  EXPECT_GE(double(found) / (found + collector.left_out()), 0.995) << collector.left_out() << " false singles";
}
