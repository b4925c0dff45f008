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

TEST(SceneSingles, RejectsANonPositiveScale) {
  EXPECT_THROW(SceneSinglesCollector(0.0), std::invalid_argument);
  EXPECT_THROW(SceneSinglesCollector(std::nan("")), std::invalid_argument);
}

}  // namespace
