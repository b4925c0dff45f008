// End to end: the whole chain on simulated chutes against the simulator's
// truth, and the same frames through the PNG and raw-file inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <glib/gstdio.h>

#include "gst_test_support.h"

using namespace rice_test;

namespace {
// mass-model=by-class: the simulator draws true masses about Table 4.10's class
// lines, and the acceptance asks for masses that follow the model in use.
const char* kChain =
    "ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=0 mass-model=by-class";

struct BatchFigures {
  guint64 singles = 0, broken = 0, truth_singles = 0, truth_broken = 0;
  double pct = NAN, truth_pct = NAN, ci95 = NAN;
  double mass_pct = NAN, truth_mass_pct = NAN, population_pct = NAN, corrected_pct = NAN;
};

BatchFigures only_batch(const RunResult& r) {
  BatchFigures b;
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.messages.size(), 1u);
  if (r.messages.empty()) return b;
  const GstStructure* s = r.messages[0];
  gst_structure_get_uint64(s, "singles", &b.singles);
  gst_structure_get_uint64(s, "broken_count", &b.broken);
  gst_structure_get_uint64(s, "truth_singles", &b.truth_singles);
  gst_structure_get_uint64(s, "truth_broken_count", &b.truth_broken);
  gst_structure_get_double(s, "broken_pct_count", &b.pct);
  gst_structure_get_double(s, "truth_broken_pct_count", &b.truth_pct);
  gst_structure_get_double(s, "broken_pct_count_ci95", &b.ci95);
  gst_structure_get_double(s, "broken_pct_mass", &b.mass_pct);
  gst_structure_get_double(s, "truth_broken_pct_mass", &b.truth_mass_pct);
  gst_structure_get_double(s, "truth_population_broken_pct_count", &b.population_pct);
  gst_structure_get_double(s, "broken_pct_count_corrected", &b.corrected_pct);
  return b;
}

struct Case {
  int seed;
  double broken_fraction;
};

class ChainVsTruth : public ::testing::TestWithParam<Case> {};
}  // namespace

// Issue acceptance: by-count broken % within 0.5 points of the truth counted
// over the kernels the simulator marks single and complete, at low coverage.
TEST_P(ChainVsTruth, BrokenPercentWithinHalfAPointOfTruth) {
  const Case c = GetParam();
  const std::string desc = "ricesimsrc num-buffers=150 coverage=0.03 seed=" + std::to_string(c.seed) +
                           " broken-fraction=" + std::to_string(c.broken_fraction) + " ! " + kChain +
                           " ! fakesink";
  const BatchFigures b = only_batch(run_pipeline(desc, "rice-batch"));
  ASSERT_GT(b.truth_singles, 2000u);
  EXPECT_NEAR(b.pct, b.truth_pct, 0.5) << "measured " << b.broken << "/" << b.singles << ", truth "
                                       << b.truth_broken << "/" << b.truth_singles;
  // By mass (eq. 4.12, the class lines) against the true masses of the same
  // kernels, drawn about those lines with 8 % scatter.
  EXPECT_NEAR(b.mass_pct, b.truth_mass_pct, 0.5);
  // The chain measures about as many singles as the simulator made.
  EXPECT_NEAR(static_cast<double>(b.singles), static_cast<double>(b.truth_singles), 0.03 * b.truth_singles);
  // And the truth itself is near the requested share (binomial, 4 sigma).
  const double p = c.broken_fraction;
  EXPECT_NEAR(b.truth_pct / 100.0, p, 4 * std::sqrt(p * (1 - p) / b.truth_singles));
}

INSTANTIATE_TEST_SUITE_P(SeedsAndShares, ChainVsTruth,
                         ::testing::Values(Case{1, 0.10}, Case{2, 0.10}, Case{3, 0.10}, Case{4, 0.25},
                                           Case{5, 0.25}, Case{6, 0.25}));

namespace {
struct TempDir {
  std::string path;
  TempDir() {
    gchar* p = g_dir_make_tmp("rice-e2e-XXXXXX", nullptr);
    path = p;
    g_free(p);
  }
  ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
};
}  // namespace

TEST(ChainInputs, PngSequenceFromRiceSimGivesTheSameResultAsRicesimsrc) {
  const char* rice_sim = g_getenv("RICE_SIM");
  ASSERT_NE(rice_sim, nullptr) << "RICE_SIM must name the rice-sim executable";
  TempDir dir;
  const std::string cmd = std::string(rice_sim) + " --seed 9 --frames 12 --output " + dir.path + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const BatchFigures png = only_batch(run_pipeline(
      "multifilesrc location=" + dir.path + "/frame_%05d.png index=0 stop-index=11 caps=image/png,framerate=20/1 "
      "! pngdec ! " + kChain + " ! fakesink",
      "rice-batch"));
  const BatchFigures direct =
      only_batch(run_pipeline("ricesimsrc seed=9 num-buffers=12 ! " + std::string(kChain) + " ! fakesink", "rice-batch"));
  EXPECT_GT(direct.singles, 100u);
  EXPECT_EQ(png.singles, direct.singles);
  EXPECT_EQ(png.broken, direct.broken);
}

TEST(ChainInputs, RawFileGivesTheSameResultAsRicesimsrc) {
  TempDir dir;
  const std::string raw = dir.path + "/frames.gray8";
  ASSERT_EQ(run_pipeline("ricesimsrc seed=4 num-buffers=8 ! filesink location=" + raw).error, "");
  const BatchFigures from_file = only_batch(run_pipeline(
      "filesrc location=" + raw + " ! rawvideoparse format=gray8 width=1360 height=1024 framerate=20/1 ! " + kChain +
          " ! fakesink",
      "rice-batch"));
  const BatchFigures direct =
      only_batch(run_pipeline("ricesimsrc seed=4 num-buffers=8 ! " + std::string(kChain) + " ! fakesink", "rice-batch"));
  EXPECT_GT(direct.singles, 50u);
  EXPECT_EQ(from_file.singles, direct.singles);
  EXPECT_EQ(from_file.broken, direct.broken);
}

// One scale, set once: the same field of view (113 x 85 mm, the thesis's
// 1360 x 1024 at 12 px/mm) rendered at 8, 12 and 20 px/mm and measured with
// ricecalib pixels-per-mm set to the render's scale and nothing else changed.
// Every scale finds its singles (recall within 1 % of the 12 px/mm run's) and
// its broken % within the 95 % interval of its truth. (The simulator places
// kernels in pixels, so each scale draws other kernels: each is compared
// with its own truth.)
TEST(ChainScale, EightTwelveAndTwentyPixelsPerMmMeasureAlike) {
  struct AtScale {
    double recall, pct, truth_pct, ci95;
  };
  std::vector<AtScale> runs;
  for (int ppm : {8, 12, 20}) {
    const int width = (int)std::lround(1360.0 * ppm / 12.0), height = (int)std::lround(1024.0 * ppm / 12.0);
    const std::string ppm_text = std::to_string(ppm);
    const std::string desc = "ricesimsrc num-buffers=150 coverage=0.03 seed=21 broken-fraction=0.2 pixels-per-mm=" +
                             ppm_text + " width=" + std::to_string(width) + " height=" + std::to_string(height) +
                             " ! ricecalib pixels-per-mm=" + ppm_text + " ! " + kChain + " ! fakesink";
    const RunResult r = run_pipeline(desc, "rice-batch");
    for (const std::string& w : r.warnings)
      EXPECT_EQ(w.find("No ricecalib"), std::string::npos) << "ricecalib was upstream: " << w;
    const BatchFigures b = only_batch(r);
    ASSERT_GT(b.truth_singles, 1500u) << ppm;
    runs.push_back({(double)b.singles / b.truth_singles, b.pct, b.truth_pct, b.ci95});
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(runs[i].recall, runs[1].recall, 0.01) << "scale " << i;
    EXPECT_NEAR(runs[i].pct, runs[i].truth_pct, runs[i].ci95) << "scale " << i;
  }
}
