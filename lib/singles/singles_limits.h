// The length and width limits of the Length-Width-Corner detector (§4.2)
// learned from the flow, so that they fit the variety being milled.
//
// The thesis fixed them at 8.2 mm and 2.7 mm for its long grain (6.6 x 2.0 mm):
// a bold variety (Japonica, Arborio: 2.7-3.2 mm wide) then loses most of its
// single kernels to "touching". Here the limits are the thesis's margins over
// the variety's own whole kernel: 8.2 / 6.6 = 1.24 times the whole-kernel
// length and 2.7 / 2.0 = 1.35 times its width, where the whole kernel is the
// longest (widest) whole-kernel mode of the objects that can be single (kept
// by the post filters, no corner), so that at the thesis's variety the
// learned limits are its fixed ones.
//
// The statistic (robust_mode.h, sample_modes): the modes of the candidates'
// lengths, each the median within +-10 % of itself, found from 19 starting
// quantiles; the whole kernel is the longest mode holding at least 10 % of
// the largest mode's count, so that a lot with two whole-kernel lengths
// (a blend, or a variety with a second, longer mode: 99 of the 500 Koklu
// "Jasmine" photos are about 7.5 mm against its 5.6 mm) keeps the longer kernels
// and the limit does not jump between the modes as their shares drift
// (docs/real-kernels.md). Broken pieces and corner-free touching pairs are
// spread out and form no such mode; a length mode 1.75-2.25 times a mode
// with at least twice its count is taken as end-to-end pairs and skipped.
// The width likewise (the widest mode), without the pairs test: a bold
// variety can be twice as wide as a slender one in a blend (Ipsala 3.6 mm,
// Basmati 1.8 mm), and pairs without a corner are rare (0.8-2.2 % of the
// candidates on the real scene with kernels drawn over each other, most of
// them such overlaps). The limit then keeps the single kernels of every
// substantial whole-kernel mode; the corner test still catches pairs.
#pragma once

#include <cstddef>
#include <deque>

#include "../stats/sorted_window.h"
#include "lwc.h"

namespace rice {

struct SinglesLimitsParams {
  size_t window = 2000;              // the most recent candidates used
  size_t min_candidates = 200;       // the limits are learned from this many candidates on
  double length_factor = 8.2 / 6.6;  // §4.2 Exp. 4.4: the 8.2 mm limit over the 6.6 mm kernels
  double width_factor = 2.7 / 2.0;   // §4.2 Exp. 4.4: the 2.7 mm limit over the 2.0 mm width
  // Until learned: what whole milled rice of any variety can be (extra-long
  // basmati about 8.5 mm, the boldest about 3.6 mm wide; the same bounds as
  // the batch's scale_implausible check, batch_warnings.h), so that the first
  // frames keep a bold variety's kernels (the thesis's 2.7 mm threw away
  // 3 % to 9 % of the first batch's bold kernels on real photos,
  // docs/real-kernels.md); the corner test still catches touching pairs.
  double warmup_max_length_mm = 12.0;
  double warmup_max_width_mm = 4.5;
};

struct SinglesLimits {
  double max_length_mm = 0.0;
  double max_width_mm = 0.0;
  bool learned = false;  // false: the fallback (too few candidates yet)
};

class SinglesLimitsEstimator {
 public:
  // Throws std::invalid_argument for nonsense parameters.
  explicit SinglesLimitsEstimator(const SinglesLimitsParams& params = {});
  // One candidate: an object kept by the post filters whose LWC corner test
  // found no corner, with its rough length and width (LwcResult). Non-finite
  // or non-positive measures are ignored.
  void add(double length_mm, double width_mm);
  size_t size() const { return lengths_.size(); }
  bool learned() const { return lengths_.size() >= params_.min_candidates; }
  // The whole kernel's length and width (the longest and the widest
  // whole-kernel mode); NaN until learned().
  double whole_length_mm() const;
  double whole_width_mm() const;
  // The learned limits, or fallback's limits (learned = false) until learned().
  SinglesLimits limits(const LwcParams& fallback) const;
  // base with the limits to use now: the learned ones, or the warm-up ones
  // until learned() (what ricesingles limits=learned applies to a frame).
  LwcParams lwc_params(const LwcParams& base) const;

 private:
  SinglesLimitsParams params_;
  std::deque<double> lengths_, widths_;        // in arrival order (the oldest leave first)
  SortedWindow sorted_lengths_, sorted_widths_;  // the same, ascending
};

}  // namespace rice
