#include "sim_random.h"

#include <algorithm>
#include <cmath>

namespace rice::sim {

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // 53 bits
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

int uniform_int(std::mt19937_64& rng, int lo, int hi) {  // inclusive
  const double u = uniform01(rng);
  return std::min(hi, lo + static_cast<int>(u * (hi - lo + 1)));
}

double standard_normal(std::mt19937_64& rng) {  // Marsaglia polar method
  for (;;) {
    const double u = 2.0 * uniform01(rng) - 1.0;
    const double v = 2.0 * uniform01(rng) - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

uint64_t poisson(std::mt19937_64& rng, double mean) {
  // Knuth's product of uniforms, in chunks: a sum of independent Poisson
  // variables is Poisson, and exp(-chunk) stays far from underflow.
  constexpr double kChunk = 30.0;
  uint64_t count = 0;
  while (mean > 0.0) {
    const double part = std::min(mean, kChunk);
    mean -= part;
    const double limit = std::exp(-part);
    double product = uniform01(rng);
    while (product > limit) {
      ++count;
      product *= uniform01(rng);
    }
  }
  return count;
}

}  // namespace rice::sim
