// The cascade of chapter 5 (Fig. 5.1): length decides the clear cases, shape
// the marginal ones. "We identify the broken grain first by length, then any
// marginal grains are classed ... by the shape" (§5.2).
#pragma once

#include <cmath>

#include "../core/object.h"
#include "length_rule.h"

namespace rice {

enum class ClassifyMethod {
  length,   // §4.1 length rule only
  shape,    // the shape posterior only (chapter 5)
  cascade,  // length further than the margin from tau, shape within it
};

struct CascadeParams {
  LengthRuleParams length;
  // Half-width of the band around tau where shape decides. The thesis gives
  // no value; 0.5 mm is three times the largest mean length error of
  // PARALLELPRINCIPALAXIS it reports (0.163 mm on broken kernels, Exp. 3.9),
  // so a kernel whose length alone is not conclusive goes to shape.
  double margin_mm = 0.5;
};

// True when the method needs the shape posterior for a kernel of this length
// (shape: always; cascade: |length - tau| <= margin, or length not measured).
inline bool needs_shape(ClassifyMethod method, double length_mm, const CascadeParams& params) {
  if (method == ClassifyMethod::shape) return true;
  if (method == ClassifyMethod::length) return false;
  return !(std::abs(length_mm - params.length.threshold_mm()) > params.margin_mm);
}

// Head or broken from the shape posterior of the broken class: broken when
// p_broken > 1/2 (the larger posterior of two classes).
inline GrainClass classify_by_posterior(double p_broken) {
  if (!(p_broken >= 0.0 && p_broken <= 1.0)) return GrainClass::unknown;
  return p_broken > 0.5 ? GrainClass::broken : GrainClass::head;
}

}  // namespace rice
