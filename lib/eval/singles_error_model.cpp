#include "singles_error_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rice {

namespace {
void check(double broken_pct, double singles_pct, double delta_singles_pct) {
  if (!std::isfinite(broken_pct) || broken_pct < 0.0 || broken_pct > 100.0)
    throw std::invalid_argument("broken percentage must be in [0, 100], got " + std::to_string(broken_pct));
  if (!std::isfinite(singles_pct) || singles_pct <= 0.0 || singles_pct > 100.0)
    throw std::invalid_argument("singles percentage P must be in (0, 100], got " + std::to_string(singles_pct));
  if (!std::isfinite(delta_singles_pct) || singles_pct + delta_singles_pct <= 0.0)
    throw std::invalid_argument("singles error delta_P must be finite with P + delta_P > 0, got " +
                                std::to_string(delta_singles_pct));
}
}  // namespace

double observed_broken_pct(double broken_pct, double singles_pct) {
  return adjusted_broken_pct(broken_pct, singles_pct, 0.0);
}

double adjusted_broken_pct(double broken_pct, double singles_pct, double delta_singles_pct) {
  check(broken_pct, singles_pct, delta_singles_pct);
  const double pb = singles_pct * broken_pct;
  return 100.0 * pb / ((100.0 - broken_pct) * (singles_pct + delta_singles_pct) + pb);
}

double singles_error_effect_pct(double broken_pct, double singles_pct, double delta_singles_pct) {
  return adjusted_broken_pct(broken_pct, singles_pct, delta_singles_pct) -
         observed_broken_pct(broken_pct, singles_pct);
}

}  // namespace rice
