#include <gtest/gtest.h>

#include "calib/figures_of_merit.h"
#include "calib_test_targets.h"

namespace {

// A perfect 20 x 15 lattice at 10 px/mm.
rice::TargetDetection perfect() {
  return calib_test::synthetic_detection([](cv::Point2d w) { return w * 10.0 + cv::Point2d(300, 200); }, 20, 15, 2.0,
                                         cv::Size(640, 480));
}

TEST(FiguresOfMerit, PerfectLatticeHasNoError) {
  const rice::FiguresOfMerit f = rice::evaluate_calibration(perfect(), rice::Calibration::uniform(10.0));
  // 12 mm = 6 steps: (20 - 6) * 15 horizontal, 20 * (15 - 6) vertical, 2 (20 -
  // 6)(15 - 6) diagonal pairs.
  EXPECT_EQ(f.horizontal.pairs, 14 * 15);
  EXPECT_EQ(f.vertical.pairs, 20 * 9);
  EXPECT_EQ(f.orthogonal.pairs, 14 * 15 + 20 * 9);
  EXPECT_EQ(f.diagonal.pairs, 2 * 14 * 9);
  EXPECT_EQ(f.all.pairs, f.orthogonal.pairs + f.diagonal.pairs);
  EXPECT_NEAR(f.orthogonal.mean_mm, 12.0, 1e-9);
  EXPECT_NEAR(f.diagonal.mean_mm, 12.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(f.diagonal.true_mm, 12.0 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(f.all.true_mm, 0.0);  // mixed distances
  EXPECT_NEAR(f.orthogonal.eps_sigma_um, 0.0, 1e-6);
  EXPECT_NEAR(f.all.eps_mu_um, 0.0, 1e-6);
}

TEST(FiguresOfMerit, WrongScaleGivesTheMeanErrorOnly) {
  // 12 px/mm on a 10 px/mm image: 12 mm reads 10 mm.
  const rice::FiguresOfMerit f = rice::evaluate_calibration(perfect(), rice::Calibration::uniform(12.0));
  EXPECT_NEAR(f.orthogonal.mean_mm, 10.0, 1e-9);
  EXPECT_NEAR(f.orthogonal.eps_mu_um, 2000.0, 1e-6);
  EXPECT_NEAR(f.orthogonal.eps_sigma_um, 0.0, 1e-6);
  EXPECT_NEAR(f.diagonal.eps_mu_um, 2000.0 * std::sqrt(2.0), 1e-6);
}

TEST(FiguresOfMerit, SpreadIsTheStandardDeviationOfTheDistances) {
  // x scale 10 px/mm left of x = 0 and 11 right of it: horizontal pairs read 12
  // to 13.2 mm depending on where they straddle 0; the figures are the sample
  // mean and standard deviation of measured - 12.
  rice::TargetDetection d = perfect();
  for (auto& c : d.points) c.image_px.x = 300 + (c.world_mm.x < 0 ? 10.0 : 11.0) * c.world_mm.x;
  const std::vector<rice::PairMeasure> pairs = rice::measure_pairs(d, rice::Calibration::uniform(10.0));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& p : pairs)
    if (p.direction == rice::PairDirection::horizontal)
      sum += p.measured_mm - 12, sum2 += (p.measured_mm - 12) * (p.measured_mm - 12), ++n;
  const double mean = sum / n;
  const double sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  const rice::FiguresOfMerit f = rice::evaluate_calibration(d, rice::Calibration::uniform(10.0));
  EXPECT_NEAR(f.horizontal.eps_sigma_um, 1000 * sd, 1e-6);
  EXPECT_NEAR(f.horizontal.eps_mu_um, 1000 * std::abs(mean), 1e-6);
  EXPECT_GT(f.horizontal.eps_sigma_um, 100.0);
  EXPECT_NEAR(f.vertical.eps_sigma_um, 0.0, 1e-6);
}

TEST(FiguresOfMerit, PairDistanceMustBeAMultipleOfThePitch) {
  EXPECT_THROW(rice::evaluate_calibration(perfect(), rice::Calibration::uniform(10.0), 5.0), std::invalid_argument);
  EXPECT_EQ(rice::evaluate_calibration(perfect(), rice::Calibration::uniform(10.0), 2.0).horizontal.pairs, 19 * 15);
}

}  // namespace
