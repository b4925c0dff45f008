// The length rule of §4.1: broken when shorter than tau.
#pragma once

#include "../core/object.h"

namespace rice {

struct LengthRuleParams {
  double head_length_mm = 6.6;       // mean head-kernel length of the variety
  double head_fraction = 0.75;       // §4.1: broken below three quarters of it
  double broken_threshold_mm = 0.0;  // tau; > 0 overrides head_fraction * head_length_mm

  double threshold_mm() const {
    return broken_threshold_mm > 0.0 ? broken_threshold_mm : head_fraction * head_length_mm;
  }
};

inline GrainClass classify_by_length(double length_mm, const LengthRuleParams& params) {
  if (!(length_mm >= 0.0)) return GrainClass::unknown;  // NaN: not measured
  return length_mm < params.threshold_mm() ? GrainClass::broken : GrainClass::head;
}

}  // namespace rice
