// 256-bin grey-level histograms and the threshold selection of GLOBALHIST.
#pragma once

#include <array>
#include <cstdint>

namespace rice {

using Histogram256 = std::array<uint32_t, 256>;

// Otsu's threshold (GLOBALHIST, §2.3): the grey level t maximising the
// between-class variance of {<= t} and {> t}. Pixels brighter than t are
// foreground. Returns -1 for an empty histogram or one with a single
// occupied bin (no split exists). When empty bins between the classes give a
// run of equal maxima, the middle of the run (rounded down) is returned, so
// the threshold sits halfway across the gap.
int otsu_threshold(const Histogram256& histogram);

// The valley between two peaks must dip to this share of the lower peak.
constexpr double kPeakValleyFraction = 0.5;

// Result of the empty-image peak detector of §3.3.1.
struct HistogramPeaks {
  int count = 0;        // 0, 1 or 2
  int left_bin = -1;    // first peak found scanning left to right, or -1
  int right_bin = -1;   // first peak found scanning right to left, or -1
};

// §3.3.1 peak detector: normalise the histogram, smooth it with a 3-bin
// moving mean, find the first local maximum above eta scanning from the
// left and the first scanning from the right. Two peaks means the image
// (or tile) holds foreground; fewer means it is empty. eta is a fraction of
// the pixel count (0.002 for the thesis's 0.2 %), compared with the smoothed
// bins: a mass of m pixels can raise a smoothed bin to at most m/3 (m/2 at
// bin 0 or 255), so a tile of N pixels needs more than 3 * eta * N foreground
// pixels to show a peak (2 * eta * N when they are all saturated at 255).
// Flat tops: the left-to-right scan accepts a run of equal smoothed bins
// that rises from its left and descends after it, reported at its left end
// (where the right-to-left scan stops too). The thesis's strict test
// H(i) > H(i + 1) rejects them, so a noise-free frame (one grey level for the
// background, one for the kernels: each a one-bin spike, three equal bins
// after smoothing) would show no peak at all.
// Edge bins: the moving mean at bins 0 and 255 averages the two bins that
// exist; in the left-to-right scan an end bin needs only to exceed its one
// neighbour, the right-to-left scan (a rise from the left neighbour) stops at
// bin 1. So a background clipped at 0 or kernels saturated at 255 still make
// a peak, a constant or saturated image has one peak and an exactly flat
// histogram none. A frame with two peaks has them at left_bin < right_bin.
// Valley (a departure from the thesis): the two maxima found by the scans
// count as two peaks only if the smoothed histogram between them dips to at
// most kPeakValleyFraction of the lower one. The scans alone stop at the first
// local maximum from each side, and the top of one broad background peak (a
// plate with dust: grey levels 10 to 40 in a tile, a few per cent of bin noise
// on each bin) has many: the thesis's test then calls an empty dusty tile
// non-empty, Otsu splits its dust texture, and the low threshold spreads to
// the neighbouring tiles (measured in docs/segmentation.md). A kernel and its
// background are separated by a valley of a few edge pixels per bin.
// Otherwise count is 1 and left_bin, right_bin are still reported.
// Throws std::invalid_argument unless 0 <= eta < 1.
HistogramPeaks detect_histogram_peaks(const Histogram256& histogram, double eta);

// The background of a histogram split at `threshold` (pixels <= threshold are
// background): its level and the standard deviation of its noise, in bins.
// Kappa-sigma clipping, the usual estimate of a sky background under stars:
// start from the median and the MAD (x 1.4826, at least 1 bin) of the pixels
// <= threshold, then repeatedly take the mean and standard deviation of every
// pixel within 3 standard deviations of the level (pixels above the threshold
// included, so that a threshold in the middle of the noise still finds the
// whole noise peak), the deviation divided by 0.9866 (a Gaussian cut at +-3 sd
// keeps 0.9866 of its sd), until the window stops moving (at most 20 rounds).
// sigma is at least 1 / sqrt(12) bin, the rounding of the levels themselves.
// Level and sigma are 0 when no pixel is <= threshold.
struct BackgroundNoise {
  double level = 0.0;
  double sigma = 0.0;
};
BackgroundNoise estimate_background_noise(const Histogram256& histogram, int threshold);

// A tile's class above its Otsu threshold counts as foreground only when its
// mean stands this many background noise deviations above the background
// level (a contrast-to-noise ratio; a departure from the thesis, see
// foreground_threshold).
constexpr double kMinForegroundContrastToNoise = 3.0;

// The threshold of a tile (or frame) histogram that holds foreground, or -1
// when it holds none: two peaks by detect_histogram_peaks(eta) (§3.3.1), an
// Otsu threshold, and (a departure from the thesis) the mean of the pixels
// above the threshold at least kMinForegroundContrastToNoise times the
// background's noise (estimate_background_noise) above its level. Without the
// last test, a tile of noise with a faint speck or a bump in its tail (two
// peaks, valley and all) is split by Otsu through the middle of its noise: a
// single Gaussian cut at its mean has the upper class's mean 0.8 sd above the
// level, and the tile's threshold then turns half of the background into
// foreground wherever it spreads (docs/segmentation.md, "Empty frames").
// Throws std::invalid_argument unless 0 <= eta < 1.
int foreground_threshold(const Histogram256& histogram, double eta);

}  // namespace rice
