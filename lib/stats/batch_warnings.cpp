#include "batch_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "median.h"

namespace rice {

namespace {

__attribute__((format(printf, 1, 2))) std::string sentence(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

unsigned long long ull(uint64_t v) { return static_cast<unsigned long long>(v); }

}  // namespace

BatchChecks check_batch(const BatchWarningInputs& in, const BatchWarningParams& p) {
  static const std::vector<GrainSample> none;
  const std::vector<GrainSample>& grains = in.grains ? *in.grains : none;
  BatchChecks c;
  std::vector<double> lengths, widths, mixed_lot_widths;
  for (const GrainSample& g : grains) {
    lengths.push_back(g.length_mm);
    if (std::isfinite(g.width_mm)) {
      widths.push_back(g.width_mm);
      if (g.length_mm >= p.mixed_lot_min_length_fraction * in.head_length_mm) mixed_lot_widths.push_back(g.width_mm);
    }
  }
  const uint64_t n = grains.size();
  const uint64_t rejected = in.touching + in.clump + in.edge;
  c.rejected_pct = in.objects > 0 ? 100.0 * static_cast<double>(rejected) / static_cast<double>(in.objects)
                                  : not_measured();
  c.median_length_mm = median_of(lengths);
  c.median_width_mm = median_of(widths);
  c.max_length_mm = lengths.empty() ? not_measured() : *std::max_element(lengths.begin(), lengths.end());
  c.width_fit = fit_two_components(mixed_lot_widths);

  // The order of the checks is the order of the codes in the line.
  const bool wide = std::isfinite(in.ci95_half_width_pct) && in.ci95_half_width_pct > in.target_half_width_pct;
  if (n < p.min_singles || wide)
    c.warnings.push_back(
        {"few_singles",
         n == 0 ? sentence("No single kernel was measured in this batch.")
         : wide ? sentence("%llu singles give a 95 %% interval of +-%.2f points, wider than the +-%.2f asked for "
                           "(target-ci95); the batch needs more kernels.",
                           ull(n), in.ci95_half_width_pct, in.target_half_width_pct)
                : sentence("Only %llu singles, fewer than the %llu a batch should hold (thesis Exp. 4.1).", ull(n),
                           ull(p.min_singles))});
  if (in.objects > 0 && c.rejected_pct > p.max_rejected_pct)
    c.warnings.push_back(
        {"most_rejected",
         sentence("%llu of %llu objects (%.0f %%) were not measured (touching %llu, clump %llu, edge %llu), above "
                  "%.0f %%: the figures rest on the kernels that happened to lie apart; thin the flow or check the "
                  "segmentation.",
                  ull(rejected), ull(in.objects), c.rejected_pct, ull(in.touching), ull(in.clump), ull(in.edge),
                  p.max_rejected_pct)});
  const bool length_out = n >= p.min_scale_kernels &&
                          (c.median_length_mm < p.min_median_length_mm || c.median_length_mm > p.max_median_length_mm);
  const bool width_out = widths.size() >= p.min_scale_kernels &&
                         (c.median_width_mm < p.min_median_width_mm || c.median_width_mm > p.max_median_width_mm);
  if (length_out || width_out)
    c.warnings.push_back(
        {"scale_implausible",
         sentence("The singles measure %.2f mm long and %.2f mm wide (medians), outside what rice can be "
                  "(%.1f-%.1f mm long, %.1f-%.1f mm wide): check the scale (pixels per mm) or the calibration.",
                  c.median_length_mm, c.median_width_mm, p.min_median_length_mm, p.max_median_length_mm,
                  p.min_median_width_mm, p.max_median_width_mm)});
  if (!in.head_length_settled)
    c.warnings.push_back(
        {"head_length_unsettled",
         sentence("The whole-kernel length is still being learnt (head-length-auto): this batch was classified with "
                  "the provisional %.2f mm (tau %.2f mm).",
                  in.head_length_mm, in.threshold_mm)});
  const TwoComponentFit& w = c.width_fit;
  if (w.n >= p.mixed_lot_min_kernels && w.ashman_d > p.mixed_lot_ashman_d && w.minor_weight() >= p.mixed_lot_min_share)
    c.warnings.push_back(
        {"mixed_lot",
         sentence("The kernels' widths form two groups (%.2f and %.2f mm, %.0f %% in the smaller; Ashman's D %.1f > "
                  "%.1f): a blend of varieties, whose shorter whole kernels the length rule counts as broken.",
                  w.mean_low, w.mean_high, 100.0 * w.minor_weight(), w.ashman_d, p.mixed_lot_ashman_d)});
  const uint64_t below = static_cast<uint64_t>(
      std::count_if(lengths.begin(), lengths.end(), [&](double length) { return length < in.threshold_mm; }));
  if (n >= p.all_below_min_kernels &&
      static_cast<double>(below) >= p.all_below_min_share * static_cast<double>(n))
    c.warnings.push_back(
        {"all_below_threshold",
         sentence("%llu of %llu kernels (%.1f %%) are shorter than tau = %.2f mm (their median %.2f mm): the head "
                  "length does not fit this variety; set head-length-mm or head-length-auto.",
                  ull(below), ull(n), 100.0 * static_cast<double>(below) / static_cast<double>(n), in.threshold_mm,
                  c.median_length_mm)});
  return c;
}

}  // namespace rice
