// The angle between two vectors without a library arc tangent, for tests
// that only need to know it within a stated error (restore_corners' quick
// straightness test, subpixel_edge.cpp): std::atan2 costs more than the rest
// of such a test.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "math_constants.h"

namespace rice {

// What approximate_angle_between may differ from
// std::atan2(|u x v|, u . v) by, with a margin: the polynomial (Abramowitz
// and Stegun 4.4.49, coefficients to ten places) errs by at most 3.8e-8 rad
// (at t = 1; tests/lib/test_approximate_angle.cpp measures it over every
// angle), rounding adds about 1e-15.
inline constexpr double kApproximateAngleMaxError = 1e-6;

// The unsigned angle between u and v in [0, pi], as std::atan2(|u x v|, u . v)
// within kApproximateAngleMaxError; NaN when u or v is zero (the caller's
// comparisons then fail, as they must when nothing is known).
inline double approximate_angle_between(double ux, double uy, double vx, double vy) {
  const double y = std::abs(ux * vy - uy * vx), x = ux * vx + uy * vy;
  const double ax = std::abs(x);
  const double high = std::max(ax, y), low = std::min(ax, y);
  if (!(high > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double t = low / high, t2 = t * t;
  // atan(t) for t in [0, 1], Abramowitz and Stegun 4.4.49.
  double a = -0.0040540580;
  a = a * t2 + 0.0218612288;
  a = a * t2 - 0.0559098861;
  a = a * t2 + 0.0964200441;
  a = a * t2 - 0.1390853351;
  a = a * t2 + 0.1994653599;
  a = a * t2 - 0.3332985605;
  a = a * t2 + 0.9999993329;
  a *= t;
  if (y > ax) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return a;
}

}  // namespace rice
