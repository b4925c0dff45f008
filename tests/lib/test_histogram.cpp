#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "segment/histogram.h"

namespace {

using rice::detect_histogram_peaks;
using rice::Histogram256;
using rice::otsu_threshold;

Histogram256 empty_histogram() {
  Histogram256 h;
  h.fill(0);
  return h;
}

// Adds round(peak * exp(-k^2 / (2 sd^2))) at mean + k for |k| <= reach.
void add_gaussian(Histogram256& h, int mean, double sd, double peak, int reach) {
  for (int k = -reach; k <= reach; ++k) {
    const int bin = mean + k;
    if (bin < 0 || bin > 255) continue;
    h[bin] += static_cast<uint32_t>(std::lround(peak * std::exp(-k * k / (2.0 * sd * sd))));
  }
}

// ---- Otsu ----

TEST(OtsuThreshold, EmptyHistogramHasNoThreshold) { EXPECT_EQ(otsu_threshold(empty_histogram()), -1); }

TEST(OtsuThreshold, SingleOccupiedBinHasNoThreshold) {
  Histogram256 h = empty_histogram();
  h[77] = 1000;
  EXPECT_EQ(otsu_threshold(h), -1);
}

TEST(OtsuThreshold, TwoLevelsSplitHalfwayAcrossTheGap) {
  // 30 pixels at 50, 10 at 200: every t in [50, 199] gives the same split
  // {50} | {200}, so the tie rule picks the middle of the run: (50 + 199) / 2.
  Histogram256 h = empty_histogram();
  h[50] = 30;
  h[200] = 10;
  EXPECT_EQ(otsu_threshold(h), 124);
}

TEST(OtsuThreshold, TwoLevelsAtTheEndBins) {
  // {0} | {255}: run t in [0, 254], middle (0 + 254) / 2.
  Histogram256 h = empty_histogram();
  h[0] = 5;
  h[255] = 5;
  EXPECT_EQ(otsu_threshold(h), 127);
}

TEST(OtsuThreshold, ThreeBinsHandComputed) {
  // One pixel at 10, one at 20, two at 30 (N = 4, mean 22.5).
  // Split A, t in [10, 19]: {10} | {20, 30, 30}
  //   w0 = 1/4, mu0 = 10; w1 = 3/4, mu1 = 80/3 = 26.667
  //   sigma_b^2 = w0 w1 (mu1 - mu0)^2 = 3/16 * (50/3)^2 = 52.08
  // Split B, t in [20, 29]: {10, 20} | {30, 30}
  //   w0 = 1/2, mu0 = 15; w1 = 1/2, mu1 = 30
  //   sigma_b^2 = 1/4 * 15^2 = 56.25            <- the maximum
  // B wins; its run is [20, 29], middle (20 + 29) / 2 = 24.
  Histogram256 h = empty_histogram();
  h[10] = 1;
  h[20] = 1;
  h[30] = 2;
  EXPECT_EQ(otsu_threshold(h), 24);
}

TEST(OtsuThreshold, SymmetricBimodalWithGapSplitsInTheMiddleOfTheGap) {
  // Two equal Gaussians at 40 and 180 reaching +-30 bins: bins 71..149 are
  // empty, so every t in [70, 149] gives the same (optimal, by symmetry) split;
  // middle (70 + 149) / 2 = 109.
  Histogram256 h = empty_histogram();
  add_gaussian(h, 40, 10.0, 1000.0, 30);
  add_gaussian(h, 180, 10.0, 1000.0, 30);
  EXPECT_EQ(otsu_threshold(h), 109);
}

TEST(OtsuThreshold, SymmetricOverlappingBimodalSplitsAtTheCentreOfSymmetry) {
  // Mirror-symmetric about 109.5 (h[109.5 + d] == h[109.5 - d]): the split at t
  // is the mirror of the split at 219 - t, so the maximum is at 109 or 110.
  Histogram256 h = empty_histogram();
  add_gaussian(h, 60, 20.0, 1000.0, 60);
  add_gaussian(h, 159, 20.0, 1000.0, 60);
  const int t = otsu_threshold(h);
  EXPECT_GE(t, 109);
  EXPECT_LE(t, 110);
}

TEST(OtsuThreshold, UnequalBimodalFallsInTheValley) {
  // Dark background (90 %) and bright kernels (10 %): the threshold lies in
  // the valley between the modes, well away from both.
  Histogram256 h = empty_histogram();
  add_gaussian(h, 30, 5.0, 9000.0, 25);
  add_gaussian(h, 170, 12.0, 1000.0, 50);
  const int t = otsu_threshold(h);
  EXPECT_GT(t, 30 + 3 * 5);
  EXPECT_LT(t, 170 - 3 * 12);
}

// ---- §3.3.1 peak detector ----

TEST(HistogramPeaks, EmptyHistogramHasNoPeak) {
  const auto peaks = detect_histogram_peaks(empty_histogram(), 0.002);
  EXPECT_EQ(peaks.count, 0);
  EXPECT_EQ(peaks.left_bin, -1);
  EXPECT_EQ(peaks.right_bin, -1);
}

TEST(HistogramPeaks, FlatHistogramHasNoPeak) {
  // Every smoothed bin is 1/256 > eta, but none is above a neighbour.
  Histogram256 h;
  h.fill(100);
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 0);
}

TEST(HistogramPeaks, UnimodalBackgroundHasOnePeak) {
  // Both scans stop at the mode: the left scan at the first strict local
  // maximum, the right scan at the first rise coming down the right flank.
  Histogram256 h = empty_histogram();
  add_gaussian(h, 30, 4.0, 1000.0, 15);
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 1);
  EXPECT_EQ(peaks.left_bin, 30);
  EXPECT_EQ(peaks.right_bin, 30);
}

TEST(HistogramPeaks, BimodalWithForegroundAboveEtaHasTwoPeaks) {
  // Foreground 5 % of the pixels spread with sd 6: its smoothed peak is about
  // 0.05 / (sqrt(2 pi) 6) = 0.33 % > eta = 0.2 %.
  Histogram256 h = empty_histogram();
  add_gaussian(h, 30, 4.0, 19000.0, 15);   // ~190,000 px
  add_gaussian(h, 180, 6.0, 665.0, 20);    // ~10,000 px
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 2);
  EXPECT_EQ(peaks.left_bin, 30);
  EXPECT_EQ(peaks.right_bin, 180);
}

// Background A, B, A at 29, 30, 31 and c pixels in each of 179, 180, 181,
// N = 100,000 in all. Smoothed: H(180) = 3c / 3N = c / N, H(179) = H(181) =
// 2c / 3N, so the foreground peak is at 180 with height c / N.
Histogram256 background_and_block(uint32_t c) {
  Histogram256 h = empty_histogram();
  const uint32_t a = 20000;
  h[29] = a;
  h[31] = a;
  h[30] = 100000 - 2 * a - 3 * c;
  h[179] = h[180] = h[181] = c;
  return h;
}

TEST(HistogramPeaks, ForegroundJustBelowEtaIsNotAPeak) {
  // c = 199: H(180) = 0.00199 < eta = 0.002.
  const auto peaks = detect_histogram_peaks(background_and_block(199), 0.002);
  EXPECT_EQ(peaks.count, 1);
  EXPECT_EQ(peaks.left_bin, 30);
  EXPECT_EQ(peaks.right_bin, 30);
}

TEST(HistogramPeaks, ForegroundJustAboveEtaIsAPeak) {
  // c = 201: H(180) = 0.00201 > eta = 0.002.
  const auto peaks = detect_histogram_peaks(background_and_block(201), 0.002);
  EXPECT_EQ(peaks.count, 2);
  EXPECT_EQ(peaks.left_bin, 30);
  EXPECT_EQ(peaks.right_bin, 180);
}

// Fig. 3.15: a ~50-pixel fragment alone in a 170x128 tile (21,760 px). The
// thesis argues 50 / 21,760 = 0.23 % > eta = 0.2 %, but that compares the
// whole mass with eta, while the detector compares each *smoothed* bin: a
// 3-bin mean can carry at most a third of the mass, 50 / 3 / 21,760 =
// 0.077 % < 0.2 %. So by the algorithm's own definition the fragment is not a
// peak at eta = 0.2 % and the tile counts as empty, however the 50 pixels are
// spread; a peak needs > 3 * 0.002 * 21,760 = 130.6 px. The figure's caption
// (two peaks found with eta = 0.02 %) is what detects it. SMOOTHHYBRIDHIST
// keeps such a fragment anyway when a neighbouring tile has foreground: the
// empty tile borrows its threshold (see test_smooth_hybrid_hist).
Histogram256 tile_with_fragment(bool fragment_in_one_bin) {
  Histogram256 h = empty_histogram();
  add_gaussian(h, 20, 3.0, 2000.0, 12);
  uint32_t background = 0;
  for (uint32_t v : h) background += v;
  // Scale the background to leave exactly 50 pixels for the fragment.
  h[20] += 21760 - 50 - background;
  if (fragment_in_one_bin) {
    h[150] = 50;
  } else {
    for (int bin = 148; bin <= 152; ++bin) h[bin] = 10;
  }
  return h;
}

TEST(HistogramPeaks, Fig315FiftyPixelFragmentIsBelowEtaOfPointTwoPercent) {
  for (bool one_bin : {true, false}) {
    const Histogram256 h = tile_with_fragment(one_bin);
    uint32_t total = 0;
    for (uint32_t v : h) total += v;
    ASSERT_EQ(total, 21760u);
    const auto peaks = detect_histogram_peaks(h, 0.002);
    EXPECT_EQ(peaks.count, 1) << (one_bin ? "fragment in one bin" : "fragment over five bins");
    EXPECT_EQ(peaks.left_bin, 20);
    EXPECT_EQ(peaks.right_bin, 20);
  }
}

TEST(HistogramPeaks, Fig315FiftyPixelFragmentIsAPeakAtEtaOfPointZeroTwoPercent) {
  // One bin: H = 50 / 3 / 21,760 = 0.077 %; five bins of 10 (148..152):
  // H(149..151) = 30 / 3 / 21,760 = 0.046 %. Both exceed eta = 0.02 %.
  for (bool one_bin : {true, false}) {
    const auto peaks = detect_histogram_peaks(tile_with_fragment(one_bin), 0.0002);
    EXPECT_EQ(peaks.count, 2) << (one_bin ? "fragment in one bin" : "fragment over five bins");
    EXPECT_EQ(peaks.left_bin, 20);
    // Both smooth to a plateau over 149..151 (one bin: its 3-bin spread; five
    // bins: the three full windows). Coming from the right, the first rise is
    // into the plateau's left end, 149.
    EXPECT_EQ(peaks.right_bin, 149);
  }
}

TEST(HistogramPeaks, NoiseFreeTwoLevelImageHasTwoPeaksAtTheFlatTops) {
  // One grey level for the background (20) and one for the kernels (200):
  // after the 3-bin mean each is a flat top of three equal bins (19..21 and
  // 199..201), reported at its left end by both scans.
  Histogram256 h = empty_histogram();
  h[20] = 20000;
  h[200] = 1760;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 2);
  EXPECT_EQ(peaks.left_bin, 19);
  EXPECT_EQ(peaks.right_bin, 199);
}

TEST(HistogramPeaks, FlatStepOnARisingFlankIsNotAPeak) {
  // Raw 100, 100, 100, 100 at 10..13 then 400, 900, 400 at 14..16. Smoothed:
  // H(10) = 66.7, H(11) = H(12) = 100, H(13) = 200, H(14) = 466.7, H(15) =
  // 566.7, H(16) = 433.3: the flat 11..12 is followed by a rise, not a
  // descent, so the first peak is at 15.
  Histogram256 h = empty_histogram();
  for (int bin = 10; bin <= 13; ++bin) h[bin] = 100;
  h[14] = 400;
  h[15] = 900;
  h[16] = 400;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.left_bin, 15);
  EXPECT_EQ(peaks.right_bin, 15);
  EXPECT_EQ(peaks.count, 1);
}

TEST(HistogramPeaks, ConstantImageHasOnePeak) {
  // One flat top 99..101: both scans report its left end.
  Histogram256 h = empty_histogram();
  h[100] = 21760;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 1);
  EXPECT_EQ(peaks.left_bin, 99);
  EXPECT_EQ(peaks.right_bin, 99);
}

TEST(HistogramPeaks, SaturatedImageHasOnePeakAt255) {
  Histogram256 h = empty_histogram();
  h[255] = 21760;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 1);
  EXPECT_EQ(peaks.left_bin, 255);
  EXPECT_EQ(peaks.right_bin, 255);
}

TEST(HistogramPeaks, BlackImageHasOnePeakAt0) {
  Histogram256 h = empty_histogram();
  h[0] = 21760;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 1);
  EXPECT_EQ(peaks.left_bin, 0);
  EXPECT_EQ(peaks.right_bin, -1);  // bin 0 has no left neighbour to rise from
}

TEST(HistogramPeaks, BackgroundClippedAt0AndKernelsSaturatedAt255AreTwoPeaks) {
  Histogram256 h = empty_histogram();
  h[0] = 15000;
  h[1] = 5000;
  h[254] = 300;
  h[255] = 1460;
  const auto peaks = detect_histogram_peaks(h, 0.002);
  EXPECT_EQ(peaks.count, 2);
  EXPECT_EQ(peaks.left_bin, 0);
  EXPECT_EQ(peaks.right_bin, 255);
}

TEST(HistogramPeaks, RejectsEtaOutsideTheUnitInterval) {
  const Histogram256 h = empty_histogram();
  EXPECT_THROW(detect_histogram_peaks(h, -0.001), std::invalid_argument);
  EXPECT_THROW(detect_histogram_peaks(h, 1.0), std::invalid_argument);
  EXPECT_THROW(detect_histogram_peaks(h, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  try {
    detect_histogram_peaks(h, 2.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("eta"), std::string::npos);
  }
}

// ---- Background noise and the foreground test ----

TEST(BackgroundNoise, AGaussianPeakGivesItsMeanAndSd) {
  Histogram256 h = empty_histogram();
  add_gaussian(h, 14, 2.0, 2000.0, 12);
  for (const int threshold : {100, 14, 12}) {  // far above; through the peak's middle; below it
    const rice::BackgroundNoise b = rice::estimate_background_noise(h, threshold);
    EXPECT_NEAR(b.level, 14.0, 0.02) << threshold;
    EXPECT_NEAR(b.sigma, 2.0, 0.04) << threshold;
  }
}

TEST(BackgroundNoise, KernelsAboveTheThresholdLeaveItAlone) {
  Histogram256 h = empty_histogram();
  add_gaussian(h, 14, 2.0, 2000.0, 12);
  add_gaussian(h, 185, 6.0, 3000.0, 20);  // more kernel pixels than background
  const rice::BackgroundNoise b = rice::estimate_background_noise(h, otsu_threshold(h));
  EXPECT_NEAR(b.level, 14.0, 0.02);
  EXPECT_NEAR(b.sigma, 2.0, 0.04);
}

TEST(BackgroundNoise, OneLevelHasTheRoundingSdAndNoPixelBelowGivesZero) {
  Histogram256 h = empty_histogram();
  h[30] = 500;
  const rice::BackgroundNoise one = rice::estimate_background_noise(h, 200);
  EXPECT_DOUBLE_EQ(one.level, 30.0);
  EXPECT_DOUBLE_EQ(one.sigma, 1.0 / std::sqrt(12.0));
  const rice::BackgroundNoise none = rice::estimate_background_noise(h, 10);
  EXPECT_EQ(none.level, 0.0);
  EXPECT_EQ(none.sigma, 0.0);
}

// A 40 x 30 tile of a stopped feed's 320 x 240 frame (simulator, seed 3,
// frame 577, tile row 5, column 7): background noise (sd 2 on 13) and a faint
// speck of about 20 px at grey 22 to 28. The speck makes a second peak with a
// valley, so the §3.3.1 test alone calls the tile foreground, and Otsu splits
// it at 13, through the middle of the noise.
Histogram256 noise_and_faint_speck() {
  const uint32_t counts[] = {0, 0, 0, 0, 0, 0, 0, 5, 17, 38, 90, 139, 224, 227, 194,
                             135, 69, 34, 6, 3, 2, 0, 1, 3, 2, 4, 3, 3, 1};
  Histogram256 h = empty_histogram();
  for (int i = 0; i < 29; ++i) h[i] = counts[i];
  return h;
}

TEST(ForegroundThreshold, ANoiseSplitIsNoForeground) {
  const Histogram256 h = noise_and_faint_speck();
  ASSERT_EQ(detect_histogram_peaks(h, 0.002).count, 2);
  ASSERT_EQ(otsu_threshold(h), 13);
  // The class above 13 has its mean about 1.2 sd above the level (a Gaussian
  // cut at its mean: 0.8 sd), under the 3 sd asked for.
  EXPECT_EQ(rice::foreground_threshold(h, 0.002), -1);
}

TEST(ForegroundThreshold, TheSameSpeckBrighterIsForeground) {
  Histogram256 h = noise_and_faint_speck();
  for (int i = 22; i < 29; ++i) {
    h[i + 40] = h[i];  // the speck at grey 62 to 68: 25 noise sd above the background
    h[i] = 0;
  }
  const int t = rice::foreground_threshold(h, 0.002);
  EXPECT_EQ(t, otsu_threshold(h));
  EXPECT_GT(t, 20);  // Otsu now isolates the speck
  EXPECT_LT(t, 62);
}

TEST(ForegroundThreshold, BackgroundAndKernelsAreForegroundAndOnePeakIsNot) {
  Histogram256 h = empty_histogram();
  add_gaussian(h, 14, 2.0, 2000.0, 12);
  EXPECT_EQ(rice::foreground_threshold(h, 0.002), -1);
  add_gaussian(h, 185, 6.0, 300.0, 20);
  EXPECT_EQ(rice::foreground_threshold(h, 0.002), otsu_threshold(h));
  EXPECT_THROW(rice::foreground_threshold(h, 1.0), std::invalid_argument);
}

}  // namespace
