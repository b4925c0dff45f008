#include "simd_dispatch.h"

#include <cstdlib>
#include <cstring>

namespace rice {

bool cpu_has_avx2() {
#if RICE_SIMD_HAVE_AVX2_TARGET
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

bool use_avx2() {
  const char* choice = std::getenv("RICE_SIMD");
  if (choice != nullptr && std::strcmp(choice, "baseline") == 0) return false;
  return cpu_has_avx2();
}

}  // namespace rice
