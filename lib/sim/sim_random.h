// Explicit random distributions of the simulators: the standard library's
// distribution algorithms are left to each implementation, the engine's output
// is not, so the frames built from these are the same everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace rice::sim {

double uniform01(std::mt19937_64& rng);                   // [0, 1), 53 bits
double uniform(std::mt19937_64& rng, double lo, double hi);  // [lo, hi)
int uniform_int(std::mt19937_64& rng, int lo, int hi);     // [lo, hi], inclusive
double standard_normal(std::mt19937_64& rng);             // Marsaglia polar method
uint64_t poisson(std::mt19937_64& rng, double mean);

}  // namespace rice::sim
