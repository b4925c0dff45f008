// Is a sample of kernel sizes one population or two? A two-component normal
// mixture fitted by EM, and Ashman's D of its components (Ashman, Bird and
// Zepf 1994): D = sqrt(2) |mu1 - mu2| / sqrt(s1^2 + s2^2). D > 2 is the usual
// mark of two clearly separated modes; one normal population fitted with two
// components gives overlapping ones and a D well below it.
#pragma once

#include <cstddef>
#include <vector>

namespace rice {

struct TwoComponentFit {
  size_t n = 0;
  double mean_low = 0.0, sd_low = 0.0;    // the component with the smaller mean
  double mean_high = 0.0, sd_high = 0.0;
  double weight_low = 0.0;                // mixing share of the lower component, in (0, 1)
  double ashman_d = 0.0;                  // 0 when the sample is too small or constant
  double minor_weight() const { return weight_low < 0.5 ? weight_low : 1.0 - weight_low; }
};

// Fits two normal components by EM, started from the split of the sorted
// values that minimises the within-group sum of squares. Fewer than 4 values,
// or values all equal, give ashman_d = 0. NaNs are ignored. Above 2 x bins
// values EM runs over bins of a 1/bins share of their range (each at its
// values' mean, with their count and spread), which for a batch's 25,000
// widths is ten times faster and moves D by under 1e-3 (tests); bins = 0
// runs it over every value.
TwoComponentFit fit_two_components(const std::vector<double>& values, int max_iterations = 200, size_t bins = 2048);

}  // namespace rice
