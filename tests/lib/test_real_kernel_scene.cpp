#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <opencv2/imgproc.hpp>

#include "koklu_test_photos.h"
#include "sim/real_kernel_scene.h"

namespace {

using rice::sim::RealKernelScene;
using rice::sim::RealSceneParams;
using rice::sim::SimFrame;

std::shared_ptr<const rice::sim::KernelPhotoSet> test_photos() {
  static const auto photos =
      std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(koklu_test_dir()));
  return photos;
}

RealSceneParams small_scene(double pixels_per_mm = 12.0, double width_mm = 40.0, double height_mm = 30.0) {
  RealSceneParams p;
  p.frame.pixels_per_mm = pixels_per_mm;
  p.frame.width = static_cast<int>(std::lround(width_mm * pixels_per_mm));
  p.frame.height = static_cast<int>(std::lround(height_mm * pixels_per_mm));
  p.frame.coverage = 0.1;
  p.frame.broken_fraction = 0.3;
  return p;
}

TEST(RealKernelScene, SameSeedGivesTheSameFrames) {
  RealKernelScene a(test_photos(), small_scene(), 3), b(test_photos(), small_scene(), 3);
  for (int f = 0; f < 3; ++f) {
    const SimFrame x = a.next_frame(), y = b.next_frame();
    ASSERT_EQ(x.kernels.size(), y.kernels.size());
    EXPECT_EQ(cv::countNonZero(x.image != y.image), 0);
    for (size_t i = 0; i < x.kernels.size(); ++i) {
      EXPECT_EQ(x.kernels[i].id, y.kernels[i].id);
      EXPECT_EQ(x.kernels[i].length_mm, y.kernels[i].length_mm);
      EXPECT_EQ(x.kernels[i].status, y.kernels[i].status);
    }
  }
  RealKernelScene c(test_photos(), small_scene(), 4);
  RealKernelScene d(test_photos(), small_scene(), 3);
  EXPECT_GT(cv::countNonZero(c.next_frame().image != d.next_frame().image), 0);
}

TEST(RealKernelScene, CoverageIsTheRequestedOne) {
  for (double coverage : {0.05, 0.15}) {
    RealSceneParams p = small_scene(12.0, 80.0, 60.0);
    p.frame.coverage = coverage;
    p.frame.render_truth_mask = true;
    RealKernelScene scene(test_photos(), p, 9);
    double covered = 0.0;
    constexpr int kFrames = 8;
    for (int f = 0; f < kFrames; ++f) {
      const SimFrame frame = scene.next_frame();
      covered += cv::countNonZero(frame.truth_mask) / double(frame.truth_mask.total());
    }
    // Tolerance: a 960 x 720 frame holds about 50 (5 %) to 150 (15 %) kernels,
    // a Poisson count, over 8 frames ~6 % relative standard error at 5 %;
    // the broken pieces' mean area is taken as half a kernel's.
    EXPECT_NEAR(covered / kFrames, coverage, 0.2 * coverage) << coverage;
  }
}

TEST(RealKernelScene, TruthInMmDoesNotDependOnTheFrameScale) {
  std::map<int, rice::sim::KernelTruth> at_12;
  std::map<int, rice::sim::KernelTruth> seen[2];
  const double scales[2] = {8.0, 20.0};
  // Placed without the monolayer's slides, which move a kernel by whole frame
  // pixels (another distance in mm at each scale); the kernels and their
  // truth are the same either way.
  const auto scene_at = [](double scale) {
    RealSceneParams p = small_scene(scale);
    p.monolayer = false;
    return p;
  };
  {
    RealKernelScene scene(test_photos(), scene_at(12.0), 21);
    for (int f = 0; f < 3; ++f)
      for (const auto& k : scene.next_frame().kernels) at_12[k.id] = k;
  }
  for (int s = 0; s < 2; ++s) {
    RealKernelScene scene(test_photos(), scene_at(scales[s]), 21);
    for (int f = 0; f < 3; ++f)
      for (const auto& k : scene.next_frame().kernels) seen[s][k.id] = k;
  }
  int compared = 0;
  for (const auto& [id, k] : at_12) {
    for (int s = 0; s < 2; ++s) {
      const auto it = seen[s].find(id);
      if (it == seen[s].end()) continue;  // in view at one scale only: at the border
      ++compared;
      EXPECT_EQ(it->second.length_mm, k.length_mm) << id;
      EXPECT_EQ(it->second.width_mm, k.width_mm) << id;
      EXPECT_EQ(it->second.area_mm2, k.area_mm2) << id;
      EXPECT_EQ(it->second.broken, k.broken) << id;
      EXPECT_EQ(it->second.variety, k.variety) << id;
      // Same place on the chute: the centroid scales with the frame.
      EXPECT_NEAR(it->second.centroid_px.x / scales[s], k.centroid_px.x / 12.0, 1e-6) << id;
    }
  }
  EXPECT_GT(compared, static_cast<int>(at_12.size()));  // most kernels at both other scales
}

// Kernels on the glass touch but do not lie on each other (monolayer): every
// group of kernels joined in the truth mask covers their summed truth area,
// less the one-pixel slivers where they meet and the pixel rounding of each
// outline (a few %). Placed as the boolean model (monolayer = false), some
// groups cover less than 90 % of it: kernels drawn over each other. Sliding
// each overlapping kernel into contact keeps it touching, so about as many
// kernels touch as in the boolean model (each overlap becomes a contact; a
// slide may also end against a third kernel, or part a kernel from one it
// touched).
TEST(RealKernelScene, InOneLayerKernelsTouchButDoNotOverlap) {
  double touching_share[2] = {0.0, 0.0};
  for (const bool monolayer : {true, false}) {
    RealSceneParams p = small_scene(12.0, 80.0, 60.0);
    p.frame.coverage = 0.15;
    p.frame.broken_fraction = 0.1;
    p.frame.render_truth_mask = true;
    p.monolayer = monolayer;
    RealKernelScene scene(test_photos(), p, 31);
    int groups = 0, overlapped = 0, kernels = 0, touching = 0;
    double smallest_cover = 1e9;
    for (int f = 0; f < 6; ++f) {
      const SimFrame frame = scene.next_frame();
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(frame.truth_mask, labels, stats, centroids, 8, CV_32S);
      std::vector<double> truth_area_px(n, 0.0);
      std::vector<int> members(n, 0);
      std::vector<bool> at_edge(n, false);
      for (const auto& k : frame.kernels) {
        ++kernels;
        touching += k.status == rice::sim::TruthStatus::touching;
        const cv::Point c(static_cast<int>(k.centroid_px.x), static_cast<int>(k.centroid_px.y));
        if (!cv::Rect(0, 0, labels.cols, labels.rows).contains(c)) continue;
        const int label = labels.at<int>(c);
        if (label == 0) continue;
        truth_area_px[label] += k.area_mm2 * 144.0;
        ++members[label];
        at_edge[label] = at_edge[label] || k.status == rice::sim::TruthStatus::edge;
      }
      for (int label = 1; label < n; ++label) {
        if (members[label] < 2 || at_edge[label]) continue;
        ++groups;
        const double cover = stats.at<int>(label, cv::CC_STAT_AREA) / truth_area_px[label];
        smallest_cover = std::min(smallest_cover, cover);
        overlapped += cover < 0.9;
      }
    }
    touching_share[monolayer ? 0 : 1] = double(touching) / kernels;
    EXPECT_GT(groups, 20) << monolayer;
    if (monolayer) {
      EXPECT_EQ(overlapped, 0) << "smallest cover " << smallest_cover;
      EXPECT_GT(smallest_cover, 0.95);
    } else {
      EXPECT_GT(overlapped, 0);
    }
  }
  EXPECT_NEAR(touching_share[0], touching_share[1], 0.2 * touching_share[1])
      << touching_share[0] << " " << touching_share[1];
}

TEST(RealKernelScene, TruthComesFromThePhotosAtPhotoResolution) {
  RealSceneParams p = small_scene();
  p.frame.broken_fraction = 0.0;
  RealKernelScene scene(test_photos(), p, 5);
  std::set<double> photo_lengths_mm;
  for (const auto& k : test_photos()->kernels) photo_lengths_mm.insert(k.truth.length_px / p.kernels_pixels_per_mm);
  const SimFrame frame = scene.next_frame();
  ASSERT_FALSE(frame.kernels.empty());
  for (const auto& k : frame.kernels) {
    EXPECT_EQ(photo_lengths_mm.count(k.length_mm), 1u) << k.id;
    // Whole photos: broken only if shorter than 3/4 of the variety's median (a chipped photo).
    EXPECT_EQ(k.broken, k.length_mm < 0.75 * scene.variety_head_length_mm()[static_cast<size_t>(k.variety)]) << k.id;
    EXPECT_EQ(k.parent_length_mm, 0.0);
    EXPECT_EQ(k.break_type, -1) << k.id;  // uncut
  }
}

TEST(RealKernelScene, BrokenKernelsAreShorterThanThreeQuartersOfTheirParent) {
  RealSceneParams p = small_scene();
  p.frame.broken_fraction = 1.0;
  RealKernelScene scene(test_photos(), p, 6);
  int n = 0;
  int of_type[3] = {0, 0, 0};
  for (int f = 0; f < 3; ++f) {
    for (const auto& k : scene.next_frame().kernels) {
      ++n;
      EXPECT_TRUE(k.broken);
      // The break type is recorded; the three are drawn with equal probability (each ~1/3 of n > 30).
      ASSERT_GE(k.break_type, 0) << k.id;
      ASSERT_LE(k.break_type, 2) << k.id;
      ++of_type[k.break_type];
      EXPECT_LT(k.length_mm, 0.75 * k.parent_length_mm);
      // and below 3/4 of its variety's median whole kernel: broken by the standards' definition too
      EXPECT_LT(k.length_mm, 0.75 * scene.variety_head_length_mm()[static_cast<size_t>(k.variety)]);
      EXPECT_GT(k.length_mm, 0.2 * k.parent_length_mm);
    }
  }
  EXPECT_GT(n, 30);
  for (int t = 0; t < 3; ++t) EXPECT_GT(of_type[t], n / 10) << rice::sim::to_string(static_cast<rice::sim::BreakType>(t));
}

TEST(RealKernelScene, BlendSharesAreRespected) {
  RealSceneParams p = small_scene(12.0, 80.0, 60.0);
  p.frame.coverage = 0.15;
  p.blend = "Basmati:3,Karacadag:1";
  RealKernelScene scene(test_photos(), p, 8);
  ASSERT_EQ(scene.variety_shares().size(), 5u);
  EXPECT_DOUBLE_EQ(scene.variety_shares()[1], 0.75);
  EXPECT_DOUBLE_EQ(scene.variety_shares()[4], 0.25);
  int basmati = 0, total = 0;
  for (int f = 0; f < 6; ++f) {
    for (const auto& k : scene.next_frame().kernels) {
      ++total;
      ASSERT_TRUE(k.variety == 1 || k.variety == 4) << k.variety;
      if (k.variety == 1) ++basmati;
    }
  }
  ASSERT_GT(total, 400);
  // Binomial: sd of the share sqrt(0.75 * 0.25 / 400) = 0.022; 3 sd.
  EXPECT_NEAR(double(basmati) / total, 0.75, 0.066);
}

TEST(RealKernelScene, BadBlendThrowsNamingTheVariety) {
  RealSceneParams p = small_scene();
  p.blend = "Basmati:0.5,Carnaroli:0.5";
  try {
    RealKernelScene scene(test_photos(), p, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Carnaroli"), std::string::npos) << e.what();
  }
  p.blend = "Basmati:x";
  EXPECT_THROW(RealKernelScene(test_photos(), p, 1), std::invalid_argument);
  p.blend = "";
  p.kernels_pixels_per_mm = -1.0;
  EXPECT_THROW(RealKernelScene(test_photos(), p, 1), std::invalid_argument);
}

TEST(RealKernelScene, KernelsCutByTheFrameAreEdge) {
  RealKernelScene scene(test_photos(), small_scene(), 12);
  int edge = 0;
  for (int f = 0; f < 3; ++f) {
    const SimFrame frame = scene.next_frame();
    for (const auto& k : frame.kernels) {
      const double half_mm = 0.5 * k.length_mm * 12.0;
      const bool inside = k.centroid_px.x > half_mm + 2 && k.centroid_px.y > half_mm + 2 &&
                          k.centroid_px.x < frame.image.cols - half_mm - 2 &&
                          k.centroid_px.y < frame.image.rows - half_mm - 2;
      if (inside) {
        EXPECT_NE(k.status, rice::sim::TruthStatus::edge) << k.id;
      }
      if (k.status == rice::sim::TruthStatus::edge) ++edge;
    }
  }
  EXPECT_GT(edge, 0);
}

}  // namespace

namespace {

// A hand-made photo kernel: a 6 x 6 px block of grey 210 with its outer ring
// of mask pixels at 130 (the photo's mixed pixels), a one-pixel halo of 30
// just outside the mask and 12 one pixel further, on a background of 10, in a
// 20 x 20 patch. Median kernel grey 210 (20 of the 36 mask pixels).
rice::sim::PhotoKernel hand_made_kernel() {
  rice::sim::PhotoKernel k;
  k.mask = cv::Mat::zeros(20, 20, CV_8UC1);
  k.mask(cv::Rect(7, 7, 6, 6)).setTo(255);
  k.grey = cv::Mat(20, 20, CV_8UC1, cv::Scalar(10));
  k.grey(cv::Rect(5, 5, 10, 10)).setTo(12);
  k.grey(cv::Rect(6, 6, 8, 8)).setTo(30);
  k.grey(cv::Rect(7, 7, 6, 6)).setTo(130);
  k.grey(cv::Rect(8, 8, 4, 4)).setTo(210);
  k.kernel_grey = 210.0;
  k.background_grey = 10.0;
  return k;
}

}  // namespace

TEST(PhotoShareAndLight, WithThePhotoRimEachPixelHoldsItsGreyOverTheBackground) {
  const rice::sim::PhotoKernel k = hand_made_kernel();
  cv::Mat share, light;
  rice::sim::photo_share_and_light(k, k.mask, cv::Mat(), 185.0, true, 4, share, light);
  // Interior: fully covered, light (210 - 10) / (210 - 10) * 185.
  EXPECT_NEAR(share.at<float>(9, 9), 1.0f, 1e-4);
  EXPECT_NEAR(light.at<float>(9, 9), 185.0f, 1e-3);
  // The mask's boundary ring: covered (130 - 10) / 200 = 0.6 of a kernel pixel.
  EXPECT_NEAR(share.at<float>(7, 9), 0.6f, 1e-4);
  EXPECT_NEAR(light.at<float>(7, 9), 0.6f * 185.0f, 1e-3);
  // The halo beyond the mask, which a mask-times-grey rendering drops: 20 / 200, then 2 / 200.
  EXPECT_NEAR(share.at<float>(6, 9), 0.1f, 1e-4);
  EXPECT_NEAR(light.at<float>(6, 9), 0.1f * 185.0f, 1e-3);
  EXPECT_NEAR(share.at<float>(5, 9), 0.01f, 1e-4);
  // Background: nothing.
  EXPECT_NEAR(share.at<float>(1, 1), 0.0f, 1e-4);
  EXPECT_NEAR(light.at<float>(1, 1), 0.0f, 1e-3);
  // Only within rim_px of the mask: with 1 px the second halo ring is left out.
  rice::sim::photo_share_and_light(k, k.mask, cv::Mat(), 185.0, true, 1, share, light);
  EXPECT_NEAR(share.at<float>(6, 9), 0.1f, 1e-4);
  EXPECT_NEAR(share.at<float>(5, 9), 0.0f, 1e-4);
  EXPECT_NEAR(light.at<float>(5, 9), 0.0f, 1e-3);
}

TEST(PhotoShareAndLight, ABreakStaysSharpAndTheMaskRenderingIsTheMaskTimesTheGrey) {
  const rice::sim::PhotoKernel k = hand_made_kernel();
  // Cut between columns 9 and 10, keeping the left: the piece is columns 7-9.
  cv::Mat keep = cv::Mat::zeros(k.mask.size(), CV_8UC1);
  keep.colRange(0, 10).setTo(255);
  cv::Mat piece = k.mask & keep;
  cv::Mat share, light;
  rice::sim::photo_share_and_light(k, piece, keep, 185.0, true, 4, share, light);
  EXPECT_NEAR(share.at<float>(9, 9), 1.0f, 1e-4);  // the piece's last column, on the break
  EXPECT_NEAR(share.at<float>(9, 10), 0.0f, 1e-4);  // the parent beyond the break: gone
  EXPECT_NEAR(light.at<float>(9, 10), 0.0f, 1e-3);
  EXPECT_NEAR(share.at<float>(6, 10), 0.0f, 1e-4);  // and its halo
  EXPECT_NEAR(share.at<float>(6, 8), 0.1f, 1e-4);   // the piece keeps its own halo
  // photo_rim false: the 0/1 mask, and the grey * level / median grey inside it.
  rice::sim::photo_share_and_light(k, k.mask, cv::Mat(), 185.0, false, 4, share, light);
  EXPECT_NEAR(share.at<float>(7, 9), 1.0f, 1e-4);
  EXPECT_NEAR(light.at<float>(7, 9), 130.0f * 185.0f / 210.0f, 1e-3);
  EXPECT_NEAR(share.at<float>(6, 9), 0.0f, 1e-4);
  EXPECT_NEAR(light.at<float>(6, 9), 0.0f, 1e-3);
}
