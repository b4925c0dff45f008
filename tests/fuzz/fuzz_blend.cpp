// libFuzzer target: the variety table (ricesimsrc blend=,
// lib/sim/real_kernel_scene.h parse_blend): a refused table is an
// std::invalid_argument that starts "blend:"; an accepted one gives shares
// that are >= 0 and add up to 1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "sim/real_kernel_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> varieties = {"Arborio", "Basmati", "Ipsala", "Jasmine", "Karacadag"};
  try {
    const std::vector<double> shares = rice::sim::parse_blend(spec, varieties);
    double total = 0.0;
    for (double s : shares) {
      if (!(s >= 0.0 && s <= 1.0)) std::abort();
      total += s;
    }
    if (shares.size() != varieties.size() || std::fabs(total - 1.0) > 1e-9) {
      std::fprintf(stderr, "blend '%s': shares add up to %g\n", spec.c_str(), total);
      std::abort();
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("blend: ", 0) != 0) {
      std::fprintf(stderr, "blend '%s': unclear error '%s'\n", spec.c_str(), e.what());
      std::abort();
    }
  }
  return 0;
}
