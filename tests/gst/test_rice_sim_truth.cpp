// The simulator-truth contract between ricesimsrc and its readers
// (gst/common/rice-sim-truth.h): what rice_sim_truth_set writes on a buffer,
// rice_sim_truth_get and rice_sim_truth_get_counts read back.
#include <gst/gst.h>
#include <gtest/gtest.h>

#include "common/rice-sim-truth.h"

namespace {

rice::sim::FrameTruth two_kernel_truth() {
  rice::sim::FrameTruth t;
  t.counts.singles = 7;
  t.counts.broken = 2;
  t.counts.singles_mass_mg = 123.5;
  t.counts.broken_mass_mg = 20.25;
  t.counts.population = 11;
  t.counts.population_broken = 3;
  t.counts.population_mass_mg = 190.0;
  t.counts.population_broken_mass_mg = 31.5;
  rice::sim::KernelTruthRecord whole;
  whole.kernel.id = 4;
  whole.kernel.length_mm = 6.5;
  whole.kernel.width_mm = 2.0;
  whole.kernel.area_mm2 = 10.25;
  whole.kernel.centroid_px = {100.5, 200.25};
  whole.kernel.tilt_rad = 0.5;
  whole.mass_mg = 16.0;
  rice::sim::KernelTruthRecord piece;
  piece.kernel.id = 9;
  piece.kernel.length_mm = 3.0;
  piece.kernel.broken = true;
  piece.kernel.status = rice::sim::TruthStatus::edge;
  piece.kernel.parent_length_mm = 6.0;
  piece.variety = "Jasmine";
  t.kernels = {whole, piece};
  return t;
}

void expect_counts(const rice::sim::FrameTruthCounts& c) {
  EXPECT_EQ(c.singles, 7u);
  EXPECT_EQ(c.broken, 2u);
  EXPECT_DOUBLE_EQ(c.singles_mass_mg, 123.5);
  EXPECT_DOUBLE_EQ(c.broken_mass_mg, 20.25);
  EXPECT_EQ(c.population, 11u);
  EXPECT_EQ(c.population_broken, 3u);
  EXPECT_DOUBLE_EQ(c.population_mass_mg, 190.0);
  EXPECT_DOUBLE_EQ(c.population_broken_mass_mg, 31.5);
}

}  // namespace

TEST(RiceSimTruth, GetReadsBackWhatSetWrote) {
  GstBuffer* buffer = gst_buffer_new();
  ASSERT_TRUE(rice_sim_truth_set(buffer, two_kernel_truth()));
  rice::sim::FrameTruth got;
  ASSERT_TRUE(rice_sim_truth_get(buffer, &got));
  expect_counts(got.counts);
  ASSERT_EQ(got.kernels.size(), 2u);
  EXPECT_EQ(got.kernels[0].kernel.id, 4);
  EXPECT_DOUBLE_EQ(got.kernels[0].kernel.length_mm, 6.5);
  EXPECT_DOUBLE_EQ(got.kernels[0].kernel.centroid_px.y, 200.25);
  EXPECT_NEAR(got.kernels[0].kernel.tilt_rad, 0.5, 1e-12);  // carried in degrees
  EXPECT_DOUBLE_EQ(got.kernels[0].mass_mg, 16.0);
  EXPECT_FALSE(got.kernels[0].kernel.broken);
  EXPECT_EQ(got.kernels[0].kernel.status, rice::sim::TruthStatus::single);
  EXPECT_TRUE(got.kernels[1].kernel.broken);
  EXPECT_EQ(got.kernels[1].kernel.status, rice::sim::TruthStatus::edge);
  EXPECT_EQ(got.kernels[1].variety, "Jasmine");
  EXPECT_DOUBLE_EQ(got.kernels[1].kernel.parent_length_mm, 6.0);
  gst_buffer_unref(buffer);
}

TEST(RiceSimTruth, GetCountsReadsTheCountsAlone) {
  GstBuffer* buffer = gst_buffer_new();
  ASSERT_TRUE(rice_sim_truth_set(buffer, two_kernel_truth()));
  rice::sim::FrameTruthCounts counts;
  counts.singles = 99;  // overwritten, not added to
  ASSERT_TRUE(rice_sim_truth_get_counts(buffer, &counts));
  expect_counts(counts);
  gst_buffer_unref(buffer);
}

TEST(RiceSimTruth, ABufferWithoutTruthHasNone) {
  GstBuffer* buffer = gst_buffer_new();
  rice::sim::FrameTruthCounts counts;
  counts.singles = 5;
  EXPECT_FALSE(rice_sim_truth_get_counts(buffer, &counts));
  EXPECT_EQ(counts.singles, 5u);  // left alone
  rice::sim::FrameTruth truth;
  EXPECT_FALSE(rice_sim_truth_get(buffer, &truth));
  gst_buffer_unref(buffer);
}

int main(int argc, char** argv) {
  gst_init(&argc, &argv);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
