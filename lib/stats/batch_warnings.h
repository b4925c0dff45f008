// What a batch line warns about: conditions under which its figures should
// not be trusted as they stand, each with a stable code and a sentence a
// mill operator can act on (docs/reports.md lists the codes). Detection only:
// ricebatch turns the list into bus messages as conditions start and end
// (warning_tracker.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "batch_estimates.h"
#include "bimodality.h"

namespace rice {

// The thresholds, with where each comes from (docs/reports.md, "Warnings").
struct BatchWarningParams {
  // few_singles: fewer singles than this, or a Wilson 95 % half-width wider
  // than the target asked for (BatchParams::target_half_width_pct).
  uint64_t min_singles = 2000;  // thesis Exp. 4.1: batches of at least 2,000 kernels
  // most_rejected: touching + clump + edge objects above this share of all objects.
  double max_rejected_pct = 50.0;  // half the objects unmeasured: the sample is what survived, not the flow
  // scale_implausible: the singles' median length or width outside what rice
  // can be. Milled whole kernels run from about 4 mm (short grain, IRRI/USDA
  // "short" below 5.5 mm) to 8.5 mm (extra-long basmati), 1.6 to 3.5 mm wide;
  // a median over singles includes fragments, so the length bounds leave room
  // for a lot more than half broken. A scale off by a factor 1.5 leaves them.
  double min_median_length_mm = 3.0;
  double max_median_length_mm = 12.0;
  double min_median_width_mm = 1.2;
  double max_median_width_mm = 4.5;
  uint64_t min_scale_kernels = 20;  // below this, no scale check
  // mixed_lot: the widths of the kernels at least half a whole kernel long
  // (fragments' caliper widths are ill-defined) fit two normal components
  // with Ashman's D above this and at least min_share in the smaller one.
  // Measured on the simulator's kernels (docs/reports.md): a 6.6 x 2.0 mm
  // variety with 20 % broken gives D = 2.1 (fragments' widths are not quite
  // the whole kernels'), a 5.2 x 2.8 mm one 0.6, a 70/30 blend of 7.0 x 2.0
  // and 5.2 x 2.8 mm kernels 5.5. The usual D > 2 would trip on one variety;
  // 3 sits between.
  double mixed_lot_ashman_d = 3.0;
  double mixed_lot_min_share = 0.10;
  double mixed_lot_min_length_fraction = 0.5;  // of head_length_mm
  uint64_t mixed_lot_min_kernels = 100;
  // all_below_threshold: at least this share of the measured kernels shorter
  // than tau, over at least all_below_min_kernels. Not "every one": a lot of a
  // variety whose whole kernels are shorter than tau always holds a few
  // longer objects (a pair end to end without a corner, a longer kernel of
  // another kind): Karacadag (4.4 mm) under the 6.6 mm default read 99.0 to
  // 99.5 % broken on the real-kernel scene and no batch had every kernel
  // short. A lot would have to be 95 % broken to raise it falsely.
  double all_below_min_share = 0.95;
  uint64_t all_below_min_kernels = 20;
};

// What the checks look at: the batch's counts, its measured kernels, its
// interval and the head length and tau in force.
struct BatchWarningInputs {
  uint64_t objects = 0, touching = 0, clump = 0, edge = 0;
  const std::vector<GrainSample>* grains = nullptr;  // the measured singles
  double ci95_half_width_pct = 0.0;  // Wilson half-width of broken % by count; NaN without kernels
  double target_half_width_pct = 1.34;
  double threshold_mm = 0.0;         // tau
  double head_length_mm = 0.0;
  bool head_length_settled = true;
};

struct BatchWarning {
  std::string code;     // few_singles, most_rejected, scale_implausible, head_length_unsettled, mixed_lot,
                        // all_below_threshold
  std::string message;  // one sentence
};

// The figures the checks computed (reported beside the warnings) and the warnings, in a fixed code order.
struct BatchChecks {
  double rejected_pct = 0.0;                   // (touching + clump + edge) / objects; NaN without objects
  double median_length_mm = 0.0;               // NaN without kernels
  double median_width_mm = 0.0;                // NaN without widths
  double max_length_mm = 0.0;                  // NaN without kernels
  TwoComponentFit width_fit;                   // of the widths the mixed_lot check uses
  std::vector<BatchWarning> warnings;
};

BatchChecks check_batch(const BatchWarningInputs& inputs, const BatchWarningParams& params);

}  // namespace rice
