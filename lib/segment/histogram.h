// 256-bin grey-level histograms and the threshold selection of GLOBALHIST.
#pragma once

#include <array>
#include <cstdint>

namespace rice {

using Histogram256 = std::array<uint32_t, 256>;

// Otsu's threshold (GLOBALHIST, §2.3): the grey level t maximising the
// between-class variance of {<= t} and {> t}. Pixels brighter than t are
// foreground. Returns -1 for an empty histogram or one with a single
// occupied bin (no split exists).
int otsu_threshold(const Histogram256& histogram);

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
// the pixel count (0.002 for the thesis's 0.2 %).
HistogramPeaks detect_histogram_peaks(const Histogram256& histogram, double eta);

}  // namespace rice
