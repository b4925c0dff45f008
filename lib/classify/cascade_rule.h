// The cascade of chapter 5 (Fig. 5.1): length decides the clear cases, shape
// the marginal ones. "We identify the broken grain first by length, then any
// marginal grains are classed ... by the shape" (§5.2).
#pragma once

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
  // How far below tau shape still decides, when wider than margin_mm (0:
  // margin_mm on both sides, the thesis's symmetric cascade). In a blend tau
  // follows the longest variety and every whole kernel of a shorter one lies
  // under it: on the real-kernel scene a Basmati + Karacadag blend reads 56 %
  // broken against 10 % by length, Karacadag's whole kernels (4.45 mm) 1.2 mm
  // under tau (5.63 mm). Measured there (docs/real-kernels.md, "Shape where
  // the length rule cannot decide"): 1.5 mm leaves +3.2 points, 2.0 mm
  // -0.5 points (further changes nothing); on one variety it costs up to
  // 1.3 points against the length rule (Basmati).
  double margin_below_mm = 2.0;

  // The lengths where shape decides: [tau - max(margin_mm, margin_below_mm), tau + margin_mm].
  double shape_from_mm() const {
    return length.threshold_mm() - (margin_below_mm > margin_mm ? margin_below_mm : margin_mm);
  }
  double shape_to_mm() const { return length.threshold_mm() + margin_mm; }
};

// True when the method needs the shape posterior for a kernel of this length
// (shape: always; cascade: shape_from_mm() <= length <= shape_to_mm(), or
// length not measured).
inline bool needs_shape(ClassifyMethod method, double length_mm, const CascadeParams& params) {
  if (method == ClassifyMethod::shape) return true;
  if (method == ClassifyMethod::length) return false;
  return !(length_mm < params.shape_from_mm() || length_mm > params.shape_to_mm());
}

// Head or broken from the shape posterior of the broken class: broken when
// p_broken > 1/2 (the larger posterior of two classes).
inline GrainClass classify_by_posterior(double p_broken) {
  if (!(p_broken >= 0.0 && p_broken <= 1.0)) return GrainClass::unknown;
  return p_broken > 0.5 ? GrainClass::broken : GrainClass::head;
}

}  // namespace rice
