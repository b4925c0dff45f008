#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "sim/chute_sim.h"
#include "core/math_constants.h"

namespace {

using rice::sim::ChuteSimulator;
using rice::sim::KernelTruth;
using rice::sim::SimFrame;
using rice::sim::SimParams;
using rice::sim::TruthStatus;

using rice::kPi;

bool centroid_in_frame(const KernelTruth& k, const SimParams& p) {
  return k.centroid_px.x >= 0.0 && k.centroid_px.y >= 0.0 && k.centroid_px.x < p.width &&
         k.centroid_px.y < p.height;
}

// Connected components (8-connected) of a binary image.
struct Components {
  cv::Mat labels;
  cv::Mat stats;
  explicit Components(const cv::Mat& binary) {
    cv::Mat centroids;
    cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  }
  int at(const cv::Point2d& p) const {
    return labels.at<int>(static_cast<int>(p.y), static_cast<int>(p.x));
  }
  int area(int label) const { return stats.at<int>(label, cv::CC_STAT_AREA); }
  bool touches_border(int label) const {
    const int x = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int y = stats.at<int>(label, cv::CC_STAT_TOP);
    const int w = stats.at<int>(label, cv::CC_STAT_WIDTH);
    const int h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    return x == 0 || y == 0 || x + w == labels.cols || y + h == labels.rows;
  }
};

std::string message_of(const SimParams& p) {
  try {
    ChuteSimulator sim(p, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ChuteSimulator, ImageIsGray8OfRequestedSize) {
  SimParams p;
  p.width = 320;
  p.height = 200;
  ChuteSimulator sim(p, 1);
  const SimFrame a = sim.next_frame();
  EXPECT_EQ(a.image.type(), CV_8UC1);
  EXPECT_EQ(a.image.cols, 320);
  EXPECT_EQ(a.image.rows, 200);
  EXPECT_TRUE(a.truth_mask.empty());
  EXPECT_EQ(a.index, 0u);
  EXPECT_EQ(sim.next_frame().index, 1u);

  p.render_truth_mask = true;
  ChuteSimulator with_mask(p, 1);
  const SimFrame b = with_mask.next_frame();
  EXPECT_EQ(b.truth_mask.type(), CV_8UC1);
  EXPECT_EQ(b.truth_mask.size(), b.image.size());
}

TEST(ChuteSimulator, SameSeedGivesIdenticalFramesAndTruth) {
  SimParams p;
  p.width = 640;
  p.height = 480;
  ChuteSimulator a(p, 42);
  ChuteSimulator b(p, 42);
  ChuteSimulator c(p, 43);
  for (int f = 0; f < 3; ++f) {
    const SimFrame fa = a.next_frame();
    const SimFrame fb = b.next_frame();
    const SimFrame fc = c.next_frame();
    EXPECT_EQ(cv::countNonZero(fa.image != fb.image), 0);
    EXPECT_GT(cv::countNonZero(fa.image != fc.image), 1000);
    ASSERT_EQ(fa.kernels.size(), fb.kernels.size());
    for (size_t i = 0; i < fa.kernels.size(); ++i) {
      const KernelTruth& ka = fa.kernels[i];
      const KernelTruth& kb = fb.kernels[i];
      EXPECT_EQ(ka.id, kb.id);
      EXPECT_EQ(ka.length_mm, kb.length_mm);
      EXPECT_EQ(ka.width_mm, kb.width_mm);
      EXPECT_EQ(ka.area_mm2, kb.area_mm2);
      EXPECT_EQ(ka.broken, kb.broken);
      EXPECT_EQ(ka.status, kb.status);
      EXPECT_EQ(ka.centroid_px, kb.centroid_px);
      EXPECT_EQ(ka.angle_rad, kb.angle_rad);
    }
  }
}

TEST(ChuteSimulator, InvalidParamsThrowNamingTheField) {
  auto with = [](auto change) {
    SimParams p;
    change(p);
    return p;
  };
  EXPECT_NE(message_of(with([](SimParams& p) { p.width = 0; })).find("width"), std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.height = -3; })).find("height"),
            std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.coverage = -0.01; })).find("coverage"),
            std::string::npos);
  EXPECT_NE(
      message_of(with([](SimParams& p) { p.broken_fraction = 1.01; })).find("broken_fraction"),
      std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.pixels_per_mm = 0.0; })).find("pixels_per_mm"),
            std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.pixels_per_mm = -12.0; })).find("pixels_per_mm"),
            std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.supersample = 0; })).find("supersample"),
            std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) {
              p.broken_max_fraction = 0.9;
            })).find("broken_max_fraction"),
            std::string::npos);
  EXPECT_NE(message_of(with([](SimParams& p) { p.noise = std::nan(""); })).find("noise"),
            std::string::npos);
  EXPECT_THROW(rice::sim::validate(with([](SimParams& p) { p.kernel_level = 10; })),
               std::invalid_argument);
  EXPECT_NO_THROW(rice::sim::validate(SimParams{}));
}

TEST(ChuteSimulator, TruthFollowsTheLengthRule) {
  // Broken fragments are shorter than 3/4 of the nominal head length, head
  // kernels at least 0.8 of it: the truth "broken" is the §4.1 rule.
  SimParams p;
  p.broken_fraction = 0.3;
  ChuteSimulator sim(p, 7);
  int ids = 0;
  int last_id = -1;
  for (int f = 0; f < 5; ++f) {
    for (const auto& k : sim.next_frame().kernels) {
      EXPECT_EQ(k.broken, k.length_mm < 0.75 * p.head_length_mm) << "id " << k.id;
      if (k.broken) {
        EXPECT_GE(k.length_mm, p.broken_min_fraction * p.head_length_mm - 1e-9);
      } else {
        EXPECT_GE(k.length_mm, 0.8 * p.head_length_mm);
      }
      EXPECT_GT(k.id, last_id);
      last_id = k.id;
      EXPECT_GE(k.angle_rad, 0.0);
      EXPECT_LT(k.angle_rad, kPi);
      EXPECT_GT(k.area_mm2, 0.0);
      EXPECT_LT(k.area_mm2, k.length_mm * std::max(k.width_mm, k.length_mm));
      ++ids;
    }
  }
  EXPECT_GT(ids, 100);
}

TEST(ChuteSimulator, BrokenShareMatchesBrokenFraction) {
  // Kernels whose centroid lies in the frame are a sample independent of
  // size (centres are placed uniformly), so their broken count is binomial.
  SimParams p;
  p.broken_fraction = 0.2;
  ChuteSimulator sim(p, 2024);
  int total = 0;
  int broken = 0;
  for (int f = 0; f < 40; ++f) {
    for (const auto& k : sim.next_frame().kernels) {
      if (!centroid_in_frame(k, p)) continue;
      ++total;
      if (k.broken) ++broken;
    }
  }
  ASSERT_GT(total, 1000);
  const double share = static_cast<double>(broken) / total;
  const double sd = std::sqrt(p.broken_fraction * (1.0 - p.broken_fraction) / total);
  EXPECT_NEAR(share, p.broken_fraction, 4.0 * sd) << broken << " of " << total;
}

// Mean share of truth-mask pixels over frames, and its standard error.
std::pair<double, double> measured_coverage(const SimParams& p, uint64_t seed, int frames) {
  ChuteSimulator sim(p, seed);
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int f = 0; f < frames; ++f) {
    const SimFrame frame = sim.next_frame();
    const double share =
        cv::countNonZero(frame.truth_mask) / static_cast<double>(frame.truth_mask.total());
    sum += share;
    sum_sq += share * share;
  }
  const double mean = sum / frames;
  const double var = (sum_sq - frames * mean * mean) / (frames - 1);
  return {mean, std::sqrt(var / frames)};
}

TEST(ChuteSimulator, CoverageMatchesRequested) {
  // The covered share of a frame varies with the number of kernels in view
  // (Poisson: about 60 at 5 %, 13 % spread per frame); the tolerance is 4
  // standard errors of the mean over frames, measured, plus 1 % of the
  // coverage for the rendering (a footprint is the pixels covered at least
  // half).
  for (const auto& [coverage, frames] : {std::pair{0.05, 60}, std::pair{0.2, 30}}) {
    SimParams p;
    p.coverage = coverage;
    p.render_truth_mask = true;
    const auto [mean, standard_error] = measured_coverage(p, 99, frames);
    const double tolerance = 4.0 * standard_error + 0.01 * coverage;
    EXPECT_NEAR(mean, coverage, tolerance)
        << "coverage " << coverage << ", standard error " << standard_error;
    // At 20 % the test tells overlaps apart: kernels placed for a summed
    // area of 20 % would cover 1 - exp(-0.2) = 18.1 %, 9 % less.
    if (coverage == 0.2) {
      EXPECT_LT(tolerance, 0.09 * coverage);
    }
  }
}

TEST(ChuteSimulator, EveryKernelLargerThanTheFrameIsEdge) {
  // Head kernels are at least 0.8 * 6.6 mm = 63 px long; a 40 x 40 frame's
  // diagonal is 57 px: no head kernel fits.
  SimParams p;
  p.width = 40;
  p.height = 40;
  p.broken_fraction = 0.0;
  p.coverage = 0.3;
  ChuteSimulator sim(p, 5);
  int seen = 0;
  for (int f = 0; f < 50; ++f) {
    for (const auto& k : sim.next_frame().kernels) {
      EXPECT_EQ(k.status, TruthStatus::edge) << "id " << k.id;
      ++seen;
    }
  }
  EXPECT_GT(seen, 10);
}

TEST(ChuteSimulator, EdgeStatusMatchesPositionAndMask) {
  SimParams p;
  p.coverage = 0.08;
  p.render_truth_mask = true;
  ChuteSimulator sim(p, 17);
  // A convex body extends at least 1/3 of its width in every direction from
  // its centroid, at most 2/3 of its diameter. The narrowest fragment is over
  // 0.5 mm wide (0.17 mm, 2 px); the longest kernel under 8.1 mm (5.4 mm, 65 px).
  const double surely_cut_px = 0.15 * p.pixels_per_mm;
  const double surely_whole_px =
      2.0 / 3.0 * (p.head_length_mm + 6 * p.head_length_sd_mm) * p.pixels_per_mm + 1.0;
  int edges = 0;
  for (int f = 0; f < 10; ++f) {
    const SimFrame frame = sim.next_frame();
    const Components components(frame.truth_mask);
    for (const auto& k : frame.kernels) {
      const double border_distance =
          std::min({k.centroid_px.x, k.centroid_px.y, p.width - k.centroid_px.x,
                    p.height - k.centroid_px.y});
      if (border_distance < surely_cut_px) {
        EXPECT_EQ(k.status, TruthStatus::edge) << k.id;
      }
      if (border_distance > surely_whole_px) {
        EXPECT_NE(k.status, TruthStatus::edge) << k.id;
      }
      if (k.status == TruthStatus::edge) ++edges;
      if (!centroid_in_frame(k, p)) continue;
      const int label = components.at(k.centroid_px);
      ASSERT_GT(label, 0) << "centroid of kernel " << k.id << " outside the mask";
      if (k.status == TruthStatus::single) {
        EXPECT_FALSE(components.touches_border(label)) << k.id;
      }
    }
  }
  EXPECT_GT(edges, 50);
}

TEST(ChuteSimulator, SingleKernelIsAWholeMaskComponent) {
  SimParams p;
  p.coverage = 0.15;
  p.render_truth_mask = true;
  ChuteSimulator sim(p, 23);
  const double px_per_mm2 = p.pixels_per_mm * p.pixels_per_mm;
  int singles = 0;
  int touching = 0;
  for (int f = 0; f < 8; ++f) {
    const SimFrame frame = sim.next_frame();
    const Components components(frame.truth_mask);
    for (const auto& k : frame.kernels) {
      if (!centroid_in_frame(k, p) || k.status == TruthStatus::edge) continue;
      const int label = components.at(k.centroid_px);
      ASSERT_GT(label, 0);
      int others = 0;
      for (const auto& o : frame.kernels) {
        if (o.id != k.id && centroid_in_frame(o, p) && components.at(o.centroid_px) == label) {
          ++others;
        }
      }
      const double true_px = k.area_mm2 * px_per_mm2;
      const double area_px = components.area(label);
      if (k.status == TruthStatus::single) {
        ++singles;
        EXPECT_EQ(others, 0) << k.id;
        // Pixel quantisation of the outline: well under 1 px per 20 px of
        // perimeter, so a few percent at most for the smallest fragments.
        EXPECT_NEAR(area_px, true_px, std::max(0.03 * true_px, 6.0)) << k.id;
      } else {
        ++touching;
        EXPECT_TRUE(others > 0 || area_px > true_px * 1.05) << k.id;
      }
    }
  }
  EXPECT_GT(singles, 100);
  EXPECT_GT(touching, 20);
}

TEST(ChuteSimulator, ThresholdedKernelAreaMatchesTrueArea) {
  // With no noise, dust or fall-off, the midpoint between background and
  // kernel level splits each edge pixel at about half coverage (a little
  // less: the rim is brighter), so the pixel area is the true area x ppm^2.
  SimParams p;
  p.noise = 0.0;
  p.dust = 0.0;
  p.illumination_gradient = 0.0;
  p.coverage = 0.02;
  ChuteSimulator sim(p, 31);
  const double threshold = 0.5 * (p.background_level + p.kernel_level);
  int measured = 0;
  double ratio_sum = 0.0;
  for (int f = 0; f < 4; ++f) {
    const SimFrame frame = sim.next_frame();
    cv::Mat binary;
    cv::threshold(frame.image, binary, threshold, 255, cv::THRESH_BINARY);
    const Components components(binary);
    for (const auto& k : frame.kernels) {
      if (k.status != TruthStatus::single) continue;
      const double true_px = k.area_mm2 * p.pixels_per_mm * p.pixels_per_mm;
      const double ratio = components.area(components.at(k.centroid_px)) / true_px;
      EXPECT_NEAR(ratio, 1.0, 0.04) << "kernel " << k.id << " of " << true_px << " px";
      ratio_sum += ratio;
      ++measured;
    }
  }
  ASSERT_GT(measured, 40);
  EXPECT_NEAR(ratio_sum / measured, 1.0, 0.025);
}

TEST(ChuteSimulator, BodyIsUniformAndRimBrighter) {
  SimParams p;
  p.noise = 0.0;
  p.dust = 0.0;
  p.illumination_gradient = 0.0;
  p.coverage = 0.03;
  p.render_truth_mask = true;
  ChuteSimulator sim(p, 8);
  const SimFrame frame = sim.next_frame();
  // 4 px (0.33 mm) in from the edge is past the 0.15 mm rim.
  cv::Mat body;
  cv::erode(frame.truth_mask, body, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
  int in_body = 0;
  int near_level = 0;
  for (int y = 0; y < body.rows; ++y) {
    for (int x = 0; x < body.cols; ++x) {
      if (!body.at<uint8_t>(y, x)) continue;
      ++in_body;
      if (std::abs(frame.image.at<uint8_t>(y, x) - p.kernel_level) <= 0.06 * p.kernel_level) {
        ++near_level;
      }
    }
  }
  ASSERT_GT(in_body, 10000);
  EXPECT_GT(near_level, 0.99 * in_body);
  double brightest = 0.0;
  cv::minMaxLoc(frame.image, nullptr, &brightest, nullptr, nullptr, frame.truth_mask);
  EXPECT_GT(brightest, p.kernel_level + 0.5 * (p.rim_level - p.kernel_level));
}

TEST(ChuteSimulator, DustSpecksAreSmallAndDimmerThanKernels) {
  SimParams p;
  p.coverage = 0.0;
  p.noise = 0.0;
  p.dust = 5.0;
  ChuteSimulator sim(p, 4);
  const SimFrame frame = sim.next_frame();
  EXPECT_TRUE(frame.kernels.empty());
  cv::Mat specks;
  cv::threshold(frame.image, specks, p.background_level + 8, 255, cv::THRESH_BINARY);
  const Components components(specks);
  const int count = components.stats.rows - 1;
  // 5 per 10,000 pixels: about 700 specks, some merged into clusters.
  EXPECT_GT(count, 300);
  for (int label = 1; label <= count; ++label) EXPECT_LT(components.area(label), 100);
  double brightest = 0.0;
  cv::minMaxLoc(frame.image, nullptr, &brightest);
  EXPECT_LT(brightest, 0.5 * (p.background_level + p.kernel_level));
}

TEST(ChuteSimulator, IlluminationFallsOffTowardsTheCorners) {
  SimParams p;
  p.coverage = 0.0;
  p.dust = 0.0;
  p.noise = 0.0;
  p.background_level = 100;
  p.illumination_gradient = 0.3;
  ChuteSimulator sim(p, 1);
  const SimFrame frame = sim.next_frame();
  const int centre = frame.image.at<uint8_t>(p.height / 2, p.width / 2);
  const int corner = frame.image.at<uint8_t>(0, 0);
  const int edge_middle = frame.image.at<uint8_t>(p.height / 2, 0);
  EXPECT_EQ(centre, 100);
  EXPECT_LT(corner, edge_middle);
  EXPECT_LT(edge_middle, centre);
  // The background falls off less than the kernels' full gradient.
  EXPECT_GT(corner, (1.0 - p.illumination_gradient) * centre);
}

}  // namespace

TEST(ChuteSimulatorTumbling, NoTumblingByDefaultAndTheSameFramesAsBefore) {
  SimParams with_zero;
  with_zero.tumbling_fraction = 0.0;
  EXPECT_EQ(SimParams{}.tumbling_fraction, 0.0);
  ChuteSimulator a(SimParams{}, 5), b(with_zero, 5);
  for (int f = 0; f < 2; ++f) {
    const SimFrame fa = a.next_frame(), fb = b.next_frame();
    EXPECT_EQ(cv::countNonZero(fa.image != fb.image), 0);
    for (const auto& k : fa.kernels) EXPECT_EQ(k.tilt_rad, 0.0);
  }
}

TEST(ChuteSimulatorTumbling, ShareAndRangeOfTilts) {
  SimParams p;
  p.tumbling_fraction = 0.3;
  p.max_tilt_deg = 60.0;
  ChuteSimulator sim(p, 8);
  int tilted = 0, total = 0;
  for (int f = 0; f < 6; ++f) {
    for (const auto& k : sim.next_frame().kernels) {
      ++total;
      tilted += k.tilt_rad > 0.0;
      EXPECT_GE(k.tilt_rad, 0.0);
      EXPECT_LE(k.tilt_rad, 60.0 * kPi / 180.0 + 1e-12);
    }
  }
  ASSERT_GT(total, 200);
  // Binomial: within 4 standard deviations of 30 %.
  EXPECT_NEAR(static_cast<double>(tilted) / total, 0.3, 4.0 * std::sqrt(0.3 * 0.7 / total));
}

TEST(ChuteSimulatorTumbling, TiltedKernelIsForeshortenedButTruthKeepsItsTrueSize) {
  // Scaling the outline by cos(tilt) along its axis scales its area by
  // cos(tilt): the seen footprint of a single kernel is area_mm2 * cos(tilt),
  // while area_mm2 and length_mm stay those of the kernel lying flat.
  SimParams p;
  p.tumbling_fraction = 1.0;
  p.max_tilt_deg = 70.0;
  p.coverage = 0.03;
  p.broken_fraction = 0.0;
  p.render_truth_mask = true;
  ChuteSimulator sim(p, 31);
  const double px_per_mm2 = p.pixels_per_mm * p.pixels_per_mm;
  int checked = 0;
  for (int f = 0; f < 4; ++f) {
    const SimFrame frame = sim.next_frame();
    const Components components(frame.truth_mask);
    for (const auto& k : frame.kernels) {
      if (k.status != TruthStatus::single || !centroid_in_frame(k, p)) continue;
      const double seen_px = k.area_mm2 * std::cos(k.tilt_rad) * px_per_mm2;
      if (seen_px < 300.0) continue;  // steep tilts leave a few pixels: quantisation dominates
      const int label = components.at(k.centroid_px);
      ASSERT_GT(label, 0);
      EXPECT_NEAR(components.area(label), seen_px, std::max(0.04 * seen_px, 8.0)) << k.id;
      EXPECT_GT(k.length_mm, 0.8 * p.head_length_mm);  // the true length, not the seen one
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(ChuteSimulatorTumbling, InvalidTumblingParamsNameTheField) {
  SimParams p;
  p.tumbling_fraction = 1.5;
  EXPECT_NE(message_of(p).find("tumbling_fraction"), std::string::npos);
  p.tumbling_fraction = 0.1;
  p.max_tilt_deg = 100.0;
  EXPECT_NE(message_of(p).find("max_tilt_deg"), std::string::npos);
}

namespace {

TEST(ChuteSimulatorLens, NoLensByDefaultAndTheSameFramesAsBefore) {
  EXPECT_EQ(SimParams{}.lens.focal_px, 0.0);
  SimParams none;
  none.lens = rice::sim::lens_preset("none");
  ChuteSimulator a(SimParams{}, 9), b(none, 9);
  for (int f = 0; f < 2; ++f) {
    const SimFrame fa = a.next_frame(), fb = b.next_frame();
    EXPECT_EQ(cv::countNonZero(fa.image != fb.image), 0);
    ASSERT_EQ(fa.kernels.size(), fb.kernels.size());
  }
}

TEST(ChuteSimulatorLens, KernelsAreSeenThroughTheLensWithTheirTrueSizeInTruth) {
  SimParams p;
  p.noise = 0.0;
  p.dust = 0.0;
  p.illumination_gradient = 0.0;
  p.coverage = 0.03;
  p.lens = rice::sim::lens_preset("8mm");
  ChuteSimulator sim(p, 31);
  const rice::sim::LensModel lens(rice::sim::lens_preset("8mm", p.pixels_per_mm), cv::Size(p.width, p.height));
  const double threshold = 0.5 * (p.background_level + p.kernel_level);
  int measured = 0;
  double min_uniform_ratio = 1e9, max_uniform_ratio = 0;
  for (int f = 0; f < 3; ++f) {
    const SimFrame frame = sim.next_frame();
    cv::Mat binary;
    cv::threshold(frame.image, binary, threshold, 255, cv::THRESH_BINARY);
    const Components components(binary);
    for (const auto& k : frame.kernels) {
      if (k.status != TruthStatus::single) continue;
      EXPECT_GT(k.length_mm, 0.2 * p.head_length_mm);
      EXPECT_LT(k.length_mm, 1.3 * p.head_length_mm);
      // The lens's local area scale at the kernel: |det| of the Jacobian of to_px, by differences.
      const cv::Point2d mm = lens.to_mm(k.centroid_px - cv::Point2d(0.5, 0.5));
      const double h = 0.05;
      const cv::Point2d dx = (lens.to_px(mm + cv::Point2d(h, 0)) - lens.to_px(mm - cv::Point2d(h, 0))) / (2 * h);
      const cv::Point2d dy = (lens.to_px(mm + cv::Point2d(0, h)) - lens.to_px(mm - cv::Point2d(0, h))) / (2 * h);
      const double px_per_mm2 = std::abs(dx.x * dy.y - dx.y * dy.x);
      const double area_px = components.area(components.at(k.centroid_px));
      EXPECT_NEAR(area_px / (k.area_mm2 * px_per_mm2), 1.0, 0.05) << "kernel " << k.id;
      const double uniform_ratio = area_px / (k.area_mm2 * p.pixels_per_mm * p.pixels_per_mm);
      min_uniform_ratio = std::min(min_uniform_ratio, uniform_ratio);
      max_uniform_ratio = std::max(max_uniform_ratio, uniform_ratio);
      ++measured;
    }
  }
  ASSERT_GT(measured, 30);
  // The barrel distortion shrinks the kernels towards the corners: a uniform scale is wrong by > 12 %.
  EXPECT_LT(min_uniform_ratio, 0.88);
  EXPECT_GT(max_uniform_ratio, 0.95);
}

TEST(ChuteSimulatorLens, InvalidLensNamesTheField) {
  SimParams p;
  p.lens.k1 = -0.1;  // no focal length
  EXPECT_NE(message_of(p).find("SimParams.lens"), std::string::npos) << message_of(p);
}

}  // namespace
