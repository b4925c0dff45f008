// The median of a sample (the mean of the two middle values for an even count).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "../core/object.h"

namespace rice {

// Takes its own copy (partially reordered); NaN for an empty sample. Any
// arithmetic sample (grey levels, areas, lengths).
template <typename T = double>
double median_of(std::vector<T> v) {
  if (v.empty()) return not_measured();
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  double m = static_cast<double>(v[mid]);
  if (v.size() % 2 == 0)
    m = 0.5 * (m + static_cast<double>(*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid))));
  return m;
}

}  // namespace rice
