// Global threshold selection from a frame's histogram, besides Otsu's
// (GLOBALHIST, otsu_threshold in histogram.h): NAIVETHRESH and
// MINERRORTHRESH of §2.3 / §3.3. A pixel brighter than the threshold is
// foreground. Each returns -1 when the histogram has fewer than two occupied
// bins (no split exists).
#pragma once

#include "histogram.h"

namespace rice {

// NAIVETHRESH (§2.3, Figure 2.3.1): the threshold halfway between the mean
// grey level of the background class and that of the foreground class. The
// classes depend on the threshold, so it is found as the fixed point
// t = floor((mean{<= t} + mean{> t}) / 2), iterated from the frame's mean
// grey level (Ridler and Calvard's intermeans iteration; at most 256 steps).
// Two spikes at a and b > a give floor((a + b) / 2) whatever their counts.
int intermeans_threshold(const Histogram256& histogram);

// MINERRORTHRESH (§2.3, Kittler and Illingworth): the threshold minimising
// J(t) = 1 + 2 (P1 ln s1 + P2 ln s2) - 2 (P1 ln P1 + P2 ln P2), where P, s are
// the share and standard deviation of {<= t} and {> t}: the split whose two
// fitted Gaussians best explain the histogram. A class of one grey level has
// no spread, so each class variance gets the 1/12 grey level^2 of quantising a
// continuous level into a bin; without it a noise-free frame would give
// ln 0. A run of equal minima gives its middle (rounded down), as Otsu.
int minimum_error_threshold(const Histogram256& histogram);

}  // namespace rice
