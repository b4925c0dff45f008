#include "singles_limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "../stats/robust_mode.h"

namespace rice {

namespace {
// Whole kernels of one variety spread about 4 % in length and width: a
// +-10 % window holds nearly all of a whole-kernel mode and separates two
// lengths 25 % or more apart (the Koklu "Jasmine" lot's two modes, 5.5 and
// 7.45 mm).
constexpr double kModeHalfWidth = 0.10;
constexpr int kModeIterations = 10;
// A mode is a whole kernel of the flow when it holds at least this share of
// the largest mode's count: broken pieces (spread over 1/4-3/4 of the
// length) and corner-free touching pairs (0.8-2.2 % of the candidates at
// 250 kg/h on the real-kernel scene, spread over 1-2 kernel lengths) form no
// such peak; a kind of kernel of 15-20 % of the whole ones does (Jasmine's
// longer kernels: 26 % of the main mode's count).
constexpr double kMinShareOfMain = 0.10;
// End-to-end pairs: a length mode between these multiples of a mode holding
// at least kPairCountRatio times its count is taken as pairs, not kernels.
constexpr double kPairLow = 1.75, kPairHigh = 2.25, kPairCountRatio = 2.0;

// The largest whole-kernel mode of values (see singles_limits.h); NaN for none.
double largest_whole_mode(const std::vector<double>& sorted, bool reject_pairs) {
  const std::vector<SampleMode> modes = sample_modes(sorted, kModeHalfWidth, kModeIterations);
  size_t main_count = 0;
  for (const SampleMode& m : modes) main_count = std::max(main_count, m.count);
  const auto is_pairs = [&](const SampleMode& m) {
    for (const SampleMode& other : modes)
      if (m.centre >= kPairLow * other.centre && m.centre <= kPairHigh * other.centre &&
          static_cast<double>(other.count) >= kPairCountRatio * static_cast<double>(m.count))
        return true;
    return false;
  };
  double largest = NAN;
  for (const SampleMode& m : modes) {
    if (static_cast<double>(m.count) < kMinShareOfMain * static_cast<double>(main_count)) continue;
    if (reject_pairs && is_pairs(m)) continue;
    if (!(m.centre <= largest)) largest = m.centre;
  }
  return largest;
}

}  // namespace

SinglesLimitsEstimator::SinglesLimitsEstimator(const SinglesLimitsParams& p) : params_(p) {
  if (p.window < 1 || p.min_candidates < 1 || p.min_candidates > p.window)
    throw std::invalid_argument("singles limits: need 1 <= min_candidates <= window");
  if (!(p.length_factor > 1.0) || !(p.width_factor > 1.0) || !std::isfinite(p.length_factor) ||
      !std::isfinite(p.width_factor))
    throw std::invalid_argument("singles limits: length_factor and width_factor must be finite and > 1");
}

void SinglesLimitsEstimator::add(double length_mm, double width_mm) {
  if (!std::isfinite(length_mm) || !std::isfinite(width_mm) || length_mm <= 0.0 || width_mm <= 0.0) return;
  lengths_.push_back(length_mm);
  widths_.push_back(width_mm);
  sorted_lengths_.add(length_mm);
  sorted_widths_.add(width_mm);
  if (lengths_.size() > params_.window) {
    sorted_lengths_.evict(lengths_.front());
    sorted_widths_.evict(widths_.front());
    lengths_.pop_front();
    widths_.pop_front();
  }
}

double SinglesLimitsEstimator::whole_length_mm() const {
  return learned() ? largest_whole_mode(sorted_lengths_.sorted(), true) : NAN;
}

double SinglesLimitsEstimator::whole_width_mm() const {
  return learned() ? largest_whole_mode(sorted_widths_.sorted(), false) : NAN;
}

LwcParams SinglesLimitsEstimator::lwc_params(const LwcParams& base) const {
  LwcParams warmup = base;
  warmup.max_length_mm = params_.warmup_max_length_mm;
  warmup.max_width_mm = params_.warmup_max_width_mm;
  const SinglesLimits l = limits(warmup);
  LwcParams out = base;
  out.max_length_mm = l.max_length_mm;
  out.max_width_mm = l.max_width_mm;
  return out;
}

SinglesLimits SinglesLimitsEstimator::limits(const LwcParams& fallback) const {
  SinglesLimits out;
  out.max_length_mm = fallback.max_length_mm;
  out.max_width_mm = fallback.max_width_mm;
  if (!learned()) return out;
  const double length = whole_length_mm(), width = whole_width_mm();
  if (!std::isfinite(length) || !std::isfinite(width)) return out;
  out.max_length_mm = params_.length_factor * length;
  out.max_width_mm = params_.width_factor * width;
  out.learned = true;
  return out;
}

}  // namespace rice
