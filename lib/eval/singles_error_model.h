// The effect of singles-detection errors on the broken percentage (thesis
// §4.2.1, eq. 4.3-4.4, Exp. 4.2, Table 4.2).
#pragma once

namespace rice {

// eq. 4.3: the broken percentage observed when a share P (%) of the queried
// grains are singles and B (%) of them are broken: P B / ((100 - B) P + P B),
// returned in percent (it is B: the model's baseline).
double observed_broken_pct(double broken_pct, double singles_pct);

// eq. 4.4: the same when singles detection errs by delta_singles_pct (%),
// taken as head kernels counted in excess: P B / ((100 - B)(P + delta) + P B), in percent.
double adjusted_broken_pct(double broken_pct, double singles_pct, double delta_singles_pct);

// adjusted - observed: the mean error the singles errors cause, percentage points (Table 4.2).
double singles_error_effect_pct(double broken_pct, double singles_pct, double delta_singles_pct);

// All throw std::invalid_argument unless 0 <= B <= 100, 0 < P <= 100 and P + delta > 0.
}  // namespace rice
