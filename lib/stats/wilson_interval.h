// The Wilson score interval of a proportion (Wilson 1927): the 95 % interval
// the batch lines report. Unlike the thesis's 2 sqrt(B (100 - B) / n) (§4.1),
// it stays inside [0, 1] and keeps a real width at 0 % and 100 % (0 of 50:
// [0, 7.13 %]), where the symmetric formula collapses to zero width.
//
// For a weighted estimate (visibility-bias correction, mass shares) n is an
// effective sample size, and a symmetric model term (the fitted p(v|l)'s
// uncertainty, batch_estimates.h) widens each side in quadrature.
#pragma once

namespace rice {

constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile

struct WilsonInterval {
  double low = 0.0;   // fractions in [0, 1]
  double high = 0.0;
  double half_width() const { return 0.5 * (high - low); }
};

// The score interval for a share p in [0, 1] observed on n > 0 kernels (n may
// be an effective, non-integer size); z defaults to 95 %.
// Throws std::invalid_argument unless 0 <= p <= 1 and n > 0.
WilsonInterval wilson_interval(double p, double n, double z = kZ95);

// Each side of interval (around the estimate p) widened in quadrature by a
// symmetric term of standard error model_se: side' = sqrt(side^2 + (z se)^2),
// then clipped to [0, 1].
WilsonInterval widen_in_quadrature(const WilsonInterval& interval, double p, double model_se, double z = kZ95);

}  // namespace rice
