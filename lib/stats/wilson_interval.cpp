#include "wilson_interval.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rice {

WilsonInterval wilson_interval(double p, double n, double z) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("wilson_interval: the share must lie in [0, 1]");
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("wilson_interval: the sample size must be > 0");
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double spread = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  WilsonInterval w;
  w.low = std::max(0.0, centre - spread);
  w.high = std::min(1.0, centre + spread);
  if (p == 0.0) w.low = 0.0;  // exact in exact arithmetic; rounding may leave 1e-18
  if (p == 1.0) w.high = 1.0;
  return w;
}

WilsonInterval widen_in_quadrature(const WilsonInterval& interval, double p, double model_se, double z) {
  const double extra = z * model_se;
  WilsonInterval w;
  w.low = std::max(0.0, p - std::hypot(p - interval.low, extra));
  w.high = std::min(1.0, p + std::hypot(interval.high - p, extra));
  return w;
}

}  // namespace rice
