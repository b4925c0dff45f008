#include "sim/frame_truth.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice::sim;

namespace {
KernelTruth kernel(double x, double y, bool broken, TruthStatus status, int variety = -1) {
  KernelTruth k;
  k.centroid_px = {x, y};
  k.broken = broken;
  k.status = status;
  k.area_mm2 = broken ? 5.0 : 10.0;
  k.variety = variety;
  return k;
}
}  // namespace

TEST(FrameTruth, SinglesArePopulationMembersOnlyWhenTheirCentroidIsInTheFrame) {
  SimFrame frame;
  frame.image = cv::Mat(100, 200, CV_8UC1);
  frame.kernels = {kernel(10, 10, false, TruthStatus::single, 0), kernel(50, 50, true, TruthStatus::single, 1),
                   kernel(60, 60, true, TruthStatus::touching), kernel(-3, 50, false, TruthStatus::edge),
                   kernel(199.5, 99.5, true, TruthStatus::edge)};
  const std::vector<std::string> varieties = {"Basmati", "Jasmine"};
  const FrameTruth t = count_frame_truth(frame, {20, 8, 9, 21, 7}, &varieties);
  EXPECT_EQ(t.counts.singles, 2u);
  EXPECT_EQ(t.counts.broken, 1u);
  EXPECT_DOUBLE_EQ(t.counts.singles_mass_mg, 28.0);
  EXPECT_DOUBLE_EQ(t.counts.broken_mass_mg, 8.0);
  EXPECT_EQ(t.counts.population, 4u);  // the kernel at x = -3 is outside
  EXPECT_EQ(t.counts.population_broken, 3u);
  EXPECT_DOUBLE_EQ(t.counts.population_mass_mg, 44.0);
  EXPECT_DOUBLE_EQ(t.counts.population_broken_mass_mg, 24.0);
  ASSERT_EQ(t.kernels.size(), 5u);
  EXPECT_EQ(t.kernels[1].variety, "Jasmine");
  EXPECT_EQ(t.kernels[2].variety, "");
  EXPECT_DOUBLE_EQ(t.kernels[3].mass_mg, 21.0);
  EXPECT_THROW(count_frame_truth(frame, {1, 2}), std::invalid_argument);
}

TEST(FrameTruth, TrueMassesFollowTheClassLinesAndTheSeed) {
  SimFrame frame;
  frame.kernels = {kernel(1, 1, false, TruthStatus::single), kernel(2, 2, true, TruthStatus::single)};
  std::mt19937_64 a(7), b(7), c(8);
  const auto exact = draw_true_masses_mg(frame, 0.0, c);
  ASSERT_EQ(exact.size(), 2u);
  EXPECT_GT(exact[0], exact[1]);  // a whole kernel of twice the area weighs more
  const auto scattered = draw_true_masses_mg(frame, 0.1, a);
  EXPECT_EQ(scattered, draw_true_masses_mg(frame, 0.1, b));  // the same seed, the same masses
  EXPECT_NE(scattered, exact);
}
