#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include "calib/calibration_target.h"
#include "calib_test_targets.h"
#include "core/math_constants.h"
#include "sim/chute_sim.h"

namespace {

// The centroid error of a dot without dust under the 8 mm lens (binary centre
// of mass, §3.1.1: quantised by the threshold, and the lens's image of the
// dot's centre is not quite the centroid of the dot's image).
constexpr double kCleanDotUnderLensErrorPx = 0.25;

// Each detected control point matched to the rendered dot nearest to it; checks
// the centroid error (within max_error_px(point)) and that the lattice indices
// are the truth's up to one rotation / reflection and offset of the lattice.
void expect_matches_truth(const rice::TargetDetection& d, const rice::sim::RenderedTarget& t,
                          const std::function<double(const rice::ControlPoint&)>& max_error_px) {
  ASSERT_GT(d.points.size(), 20u);
  std::vector<cv::Point2i> truth_lattice;
  for (const auto& c : d.points) {
    double best = 1e9;
    cv::Point2i l;
    for (const auto& dot : t.dots) {
      const double e = std::hypot(dot.image_px.x - c.image_px.x, dot.image_px.y - c.image_px.y);
      if (e < best) best = e, l = dot.lattice;
    }
    EXPECT_LT(best, max_error_px(c)) << "control point " << c.lattice;
    truth_lattice.push_back(l);
  }
  // The map detected -> truth lattice is t = M l + o with M integer, |det M| =
  // 1: found from the points (0,0), (1,0), (0,1), then checked on all.
  std::map<std::pair<int, int>, cv::Point2i> by;
  for (size_t k = 0; k < d.points.size(); ++k) by[{d.points[k].lattice.x, d.points[k].lattice.y}] = truth_lattice[k];
  // A node with its right and lower neighbours (the dot (0, 0) itself may have
  // been dropped).
  cv::Point2i l0(0, 0);
  bool found = false;
  for (const auto& c : d.points) {
    const cv::Point2i l = c.lattice;
    if (by.count({l.x + 1, l.y}) && by.count({l.x, l.y + 1})) {
      l0 = l;
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  const cv::Point2i o = by[{l0.x, l0.y}], a = by[{l0.x + 1, l0.y}] - o, b = by[{l0.x, l0.y + 1}] - o;
  EXPECT_EQ(std::abs(a.x * b.y - a.y * b.x), 1);
  for (size_t k = 0; k < d.points.size(); ++k) {
    const cv::Point2i l = d.points[k].lattice;
    EXPECT_EQ(truth_lattice[k], o + a * (l.x - l0.x) + b * (l.y - l0.y)) << "lattice " << l;
    EXPECT_DOUBLE_EQ(d.points[k].world_mm.x, 2.0 * l.x);
    EXPECT_DOUBLE_EQ(d.points[k].world_mm.y, 2.0 * l.y);
  }
}

void expect_matches_truth(const rice::TargetDetection& d, const rice::sim::RenderedTarget& t, double max_error_px) {
  expect_matches_truth(d, t, [max_error_px](const rice::ControlPoint&) { return max_error_px; });
}

TEST(CalibrationTarget, CentroidsAndLatticeWithoutDistortion) {
  const auto t = calib_test::render(400, 300, rice::sim::lens_preset("none"));
  const rice::TargetDetection d = rice::detect_target(t.image, {});
  EXPECT_TRUE(d.dark_dots);
  expect_matches_truth(d, t, 0.2);  // binary centre of mass (§3.1.1): quantised by the threshold
  // Every complete dot in view is a control point.
  int complete = 0;
  for (const auto& dot : t.dots) complete += dot.complete;
  EXPECT_EQ(static_cast<int>(d.points.size()), complete);
  EXPECT_NEAR(d.pitch_px_estimate, 24.0, 0.1);
  EXPECT_NEAR(d.dot_diameter_px_estimate, 12.0, 0.3);
}

class RotatedUnderLens : public ::testing::TestWithParam<double> {};

TEST_P(RotatedUnderLens, LatticeFollowsRotationAndEightMmDistortion) {
  const int w = 680, h = 512;
  const auto t = calib_test::render(w, h, calib_test::lens_8mm_for(w), GetParam(), {0.6, -0.9}, 3);
  const rice::TargetDetection d = rice::detect_target(t.image, {});
  expect_matches_truth(d, t, kCleanDotUnderLensErrorPx);
  EXPECT_EQ(d.dots_off_lattice, 0);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedUnderLens, ::testing::Values(0.0, 45.0, 90.0, 17.0, -30.0));

TEST(CalibrationTarget, MissingDotsDustSixteenBitsAndBrightDots) {
  rice::sim::TargetRenderParams p;
  p.width = 480;
  p.height = 360;
  p.lens = calib_test::lens_8mm_for(p.width);
  p.missing_dots = 6;
  p.dust = 3;
  p.bit_depth = 16;
  p.rotation_deg = 10;
  const auto t = rice::sim::render_target(p, 5);
  const rice::TargetParams params;
  const rice::TargetDetection d = rice::detect_target(t.image, params);
  // Dust merged into a dot moves its centre: such dots are dropped when their
  // area differs by more than s = max_area_deviation (5 %) from the median m of
  // their lattice neighbours' (calibration_target.cpp; only for dots with at
  // least 3 neighbours). What that test lets through: a dot kept with a speck
  // has area A <= (1 + s) m; without the speck it would itself have passed,
  // A0 >= (1 - s) m (the detector's premise; the clean dots of this target lie
  // within -4.9 % of their neighbours' median), so the speck added at most
  // dA = 2 s m pixels outside the dot, and the centre of mass moved by
  //   dA D / (A0 + dA) <= 2 s / (1 + s) * D,
  // D the distance of the added pixels' centroid from the dot's centre. For a
  // compact speck (the simulator's: a 7-gon, vertex radii within 25 % of the
  // mean) 8-connected to the dot: D <= r + rho + sqrt(2), r = sqrt(A0 / pi) <=
  // sqrt((1 + s) m / pi) the dot's radius, rho = sqrt(dA / pi) the speck's, and
  // at most one diagonal pixel between them. m <= A / (1 - s) for every kept
  // dot, so the largest kept area bounds every m. With the clean dot's own
  // error (the lens test above) the bound is 1.17 px here (the largest dot
  // 114 px: m <= 120 px, D <= 9.7 px, shift <= 0.92 px). Measured: 0.18 px on
  // this seed, at most 0.51 px on seeds 1..40; with the area test off, 1.72 px
  // on this seed.
  const double s = params.max_area_deviation;
  double largest_area_px = 0;
  for (const auto& c : d.points) largest_area_px = std::max(largest_area_px, c.area_px);
  const double m = largest_area_px / (1 - s);
  const double reach_px = std::sqrt((1 + s) * m / rice::kPi) + std::sqrt(2 * s * m / rice::kPi) + std::sqrt(2.0);
  const double dust_bound_px = kCleanDotUnderLensErrorPx + 2 * s / (1 + s) * reach_px;
  // A dot with fewer than 3 neighbours on the lattice is not compared, so its
  // centre has no bound from the test (the lattice indices are still checked);
  // one with 3 kept neighbours was compared (the test counts dropped ones too).
  std::set<long long> on_lattice;
  for (const auto& c : d.points) on_lattice.insert(rice::lattice_key(c.lattice));
  const auto compared = [&](const rice::ControlPoint& c) {
    int neighbours = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        neighbours += (dx != 0 || dy != 0) && on_lattice.count(rice::lattice_key(c.lattice + cv::Point2i(dx, dy)));
    return neighbours >= 3;
  };
  size_t bounded = 0;
  for (const auto& c : d.points) bounded += compared(c);
  EXPECT_GT(bounded, d.points.size() / 2);  // the lattice's inside: most of it
  expect_matches_truth(d, t, [&](const rice::ControlPoint& c) {
    return compared(c) ? dust_bound_px : std::numeric_limits<double>::infinity();
  });
  EXPECT_GT(d.dots_dropped_dust,
            20);  // 3 per 10,000 px: 52 specks, and dots cut small by the border
  // Bright dots on a dark field: the same image inverted gives the same control
  // points.
  cv::Mat inverted = 65535 - t.image;
  const rice::TargetDetection b = rice::detect_target(inverted, {});
  EXPECT_FALSE(b.dark_dots);
  ASSERT_EQ(b.points.size(), d.points.size());
  for (size_t k = 0; k < d.points.size(); ++k) {
    EXPECT_NEAR(b.points[k].image_px.x, d.points[k].image_px.x, 0.1);
    EXPECT_EQ(b.points[k].lattice, d.points[k].lattice);
  }
}

std::string not_found_message(const cv::Mat& image, const rice::TargetParams& params = {}) {
  try {
    rice::detect_target(image, params);
  } catch (const rice::TargetNotFound& e) {
    return e.what();
  }
  return "(found a target)";
}

TEST(CalibrationTarget, NoTargetInView) {
  const cv::Mat blank(300, 400, CV_8UC1, cv::Scalar(200));
  const std::string m = not_found_message(blank);
  EXPECT_NE(m.find("no calibration target"), std::string::npos) << m;
  EXPECT_NE(m.find("0 round dots"), std::string::npos) << m;
}

TEST(CalibrationTarget, HalfATarget) {
  rice::sim::TargetRenderParams p;
  p.width = 480;
  p.height = 360;
  p.offset_mm = {9.0, 0.0};
  p.target_size_mm = {20.0, 100.0};  // 11 columns from x = -1 to 19 mm: the
                                     // right half of the 40 mm view
  const auto t = rice::sim::render_target(p, 1);
  const std::string m = not_found_message(t.image);
  EXPECT_NE(m.find("covers only"), std::string::npos) << m;
  EXPECT_NE(m.find("lattice of 11 columns"), std::string::npos) << m;
}

TEST(CalibrationTarget, TargetOfAnotherPitch) {
  rice::sim::TargetRenderParams p;
  p.width = 480;
  p.height = 360;
  p.pitch_mm = 3.0;  // 1 mm dots at 3 mm: ratio 1/3, not 1/2
  const auto t = rice::sim::render_target(p, 1);
  const std::string m = not_found_message(t.image);
  EXPECT_NE(m.find("another pitch"), std::string::npos) << m;
  try {
    rice::detect_target(t.image, {});
  } catch (const rice::TargetNotFound& e) {
    EXPECT_NEAR(e.partial().pitch_px_estimate, 36.0, 0.1);  // 3 mm at 12 px/mm
  }
  rice::TargetParams right;
  right.pitch_mm = 3.0;
  EXPECT_NO_THROW(rice::detect_target(t.image, right));
}

TEST(CalibrationTarget, PhotoOfRice) {
  rice::sim::SimParams p;
  p.width = 640;
  p.height = 480;
  p.coverage = 0.2;
  rice::sim::ChuteSimulator sim(p, 7);
  const std::string m = not_found_message(sim.next_frame().image);
  EXPECT_NE(m.find("no calibration target"), std::string::npos) << m;
  EXPECT_NE(m.find("bright dots"), std::string::npos) << m;
}

TEST(CalibrationTarget, RejectsOtherImageTypes) {
  EXPECT_THROW(rice::detect_target(cv::Mat(10, 10, CV_32F, cv::Scalar(0)), {}), std::invalid_argument);
  EXPECT_THROW(rice::detect_target(cv::Mat(), {}), std::invalid_argument);
}

}  // namespace

// Negative lattice positions (left of and above the centre dot) get keys of
// their own: the key was a signed shift, undefined for a negative column.
TEST(CalibrationTarget, LatticeKeysAreDistinctForNegativePositions) {
  std::set<long long> keys;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y) keys.insert(rice::lattice_key({x, y}));
  EXPECT_EQ(keys.size(), 49u);
  EXPECT_EQ(rice::lattice_key({-1, 0}), static_cast<long long>(0xFFFFFFFF00000000ull));
  EXPECT_EQ(rice::lattice_key({0, -1}), static_cast<long long>(0x00000000FFFFFFFFull));
}
