#include "batch_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "../classify/length_rule.h"
#include "median.h"
#include "wilson_interval.h"

namespace rice {

const char* to_string(BiasCorrection c) {
  switch (c) {
    case BiasCorrection::none: return "none";
    case BiasCorrection::bayes: return "bayes";
    case BiasCorrection::miles_lantuejoul: return "miles-lantuejoul";
  }
  return "none";
}

ProportionInterval binomial_interval(uint64_t k, uint64_t n) {
  if (n == 0) throw std::invalid_argument("binomial_interval: sample size n is 0");
  if (k > n) throw std::invalid_argument("binomial_interval: k (" + std::to_string(k) +
                                         ") exceeds n (" + std::to_string(n) + ")");
  ProportionInterval r;
  const double nd = static_cast<double>(n);
  const double p = static_cast<double>(k) / nd;
  r.pct = 100.0 * p;
  r.half_width = 2.0 * std::sqrt(r.pct * (100.0 - r.pct) / nd);  // §4.1, Table 4.1
  const WilsonInterval w = wilson_interval(p, nd);
  r.wilson_low = 100.0 * w.low;
  r.wilson_high = 100.0 * w.high;
  r.wilson_half_width = 100.0 * w.half_width();
  return r;
}

BatchAccumulator::BatchAccumulator(const BatchParams& params) : params_(params) {
  if (!(params.batch_seconds >= 0.0) || !std::isfinite(params.batch_seconds))
    throw std::invalid_argument("batch_seconds must be a finite number >= 0");
  if (!(params.threshold_mm > 0.0) || !std::isfinite(params.threshold_mm))
    throw std::invalid_argument("threshold_mm must be a finite number > 0");
  if (!(params.head_length_mm > 0.0) || !std::isfinite(params.head_length_mm))
    throw std::invalid_argument("head_length_mm must be a finite number > 0");
  if (!(params.histogram_bin_mm > 0.0) || !(params.histogram_max_mm > params.histogram_bin_mm))
    throw std::invalid_argument("histogram bin width must be > 0 and below the histogram's extent");
  if (!(params.target_half_width_pct > 0.0)) throw std::invalid_argument("target half-width must be > 0 points");
  band_shares({}, params.band_edges, params.head_length_mm);  // validates the edges
}

void BatchAccumulator::set_threshold_mm(double threshold_mm) {
  if (threshold_mm > 0.0 && std::isfinite(threshold_mm)) params_.threshold_mm = threshold_mm;
}

void BatchAccumulator::set_head_length_mm(double head_length_mm) {
  if (head_length_mm > 0.0 && std::isfinite(head_length_mm)) params_.head_length_mm = head_length_mm;
}

void BatchAccumulator::begin_frame(int64_t pts_ns, int frame_width_px, int frame_height_px) {
  ++frames_;
  frame_width_px_ = frame_width_px;
  frame_height_px_ = frame_height_px;
  if (pts_ns >= 0) {
    if (first_pts_ns_ < 0) first_pts_ns_ = pts_ns;
    last_pts_ns_ = pts_ns;
  }
}

void BatchAccumulator::add_counts(const FrameObjectCounts& c) {
  counts_.objects += c.objects;
  counts_.singles += c.singles;
  counts_.touching += c.touching;
  counts_.edge += c.edge;
  counts_.clump += c.clump;
  counts_.dust += c.dust;
}

void BatchAccumulator::add_grain(GrainSample g) {
  if (!(g.length_mm >= 0.0) || !std::isfinite(g.length_mm) || g.grain_class == GrainClass::unknown) return;
  switch (params_.bias_correction) {
    case BiasCorrection::none: g.weight = 1.0; break;
    case BiasCorrection::bayes: g.weight = 1.0 / params_.visibility.p_visible(g.length_mm); break;  // eq. 4.7
    case BiasCorrection::miles_lantuejoul: {
      const double p = frame_width_px_ > 0 && frame_height_px_ > 0
                           ? miles_lantuejoul_probability(g.bbox_width_px, g.bbox_height_px, frame_width_px_,
                                                          frame_height_px_)
                           : 1.0;
      g.weight = 1.0 / std::max(p, 0.05);  // same floor as p(v|l): no unbounded weight
      break;
    }
  }
  grains_.push_back(g);
}

bool BatchAccumulator::full() const {
  if (!head_length_settled_) return false;  // hold the kernels until one tau can be applied to all of them
  if (params_.batch_grains > 0 && grains_.size() >= params_.batch_grains) return true;
  if (params_.batch_seconds > 0.0 && first_pts_ns_ >= 0 &&
      static_cast<double>(last_pts_ns_ - first_pts_ns_) >= params_.batch_seconds * 1e9)
    return true;
  return false;
}

BatchReport BatchAccumulator::close_batch(bool partial) {
  BatchReport r;
  r.batch = batch_index_++;
  r.partial = partial;
  r.frames = frames_;
  r.counts = counts_;
  r.measured = grains_.size();
  r.threshold_mm = params_.threshold_mm;
  r.head_length_mm = params_.head_length_mm;
  r.head_length_settled = head_length_settled_;
  r.singles_max_length_mm = singles_max_length_mm_;
  r.singles_max_width_mm = singles_max_width_mm_;
  r.singles_limits_learned = singles_limits_learned_;
  r.first_pts_ns = first_pts_ns_;
  r.last_pts_ns = last_pts_ns_;
  r.mass_model = params_.mass_model.kind;
  r.bias_correction = params_.bias_correction;
  r.histogram_bin_mm = params_.histogram_bin_mm;

  // One batch, one tau: the length rule's kernels are decided again with the batch's
  // (§4.1), and the mass model (which may depend on the class) follows.
  LengthRuleParams rule;
  rule.broken_threshold_mm = params_.threshold_mm;
  for (GrainSample& g : grains_) {
    if (g.by_length_rule) g.grain_class = classify_by_length(g.length_mm, rule);
    g.mass_mg = params_.mass_model.mass_mg(std::isfinite(g.area_mm2) ? g.area_mm2 : 0.0, g.grain_class);
  }
  BatchSums sums;
  for (const GrainSample& g : grains_) {
    const bool broken = g.grain_class == GrainClass::broken;
    sums.n++;
    sums.broken += broken;
    sums.mass += g.mass_mg;
    if (broken) sums.broken_mass += g.mass_mg;
  }
  r.broken_count = sums.broken;
  r.mass_mg = sums.mass;
  if (r.measured > 0) {
    r.interval = binomial_interval(sums.broken, r.measured);
    r.broken_pct_count = r.interval.pct;
    std::vector<double> lengths;
    lengths.reserve(grains_.size());
    for (const GrainSample& g : grains_) lengths.push_back(g.length_mm);
    r.mean_length_mm = std::accumulate(lengths.begin(), lengths.end(), 0.0) / static_cast<double>(r.measured);
    r.median_length_mm = median_of(lengths);
    r.kernels_needed = kernels_needed(r.broken_pct_count, params_.target_half_width_pct);
  }
  BatchWarningInputs checked;
  checked.objects = counts_.objects;
  checked.touching = counts_.touching;
  checked.clump = counts_.clump;
  checked.edge = counts_.edge;
  checked.grains = &grains_;
  checked.ci95_half_width_pct = r.measured > 0 ? r.interval.wilson_half_width : not_measured();
  checked.target_half_width_pct = params_.target_half_width_pct;
  checked.threshold_mm = params_.threshold_mm;
  checked.head_length_mm = params_.head_length_mm;
  checked.head_length_settled = head_length_settled_;
  r.checks = check_batch(checked, params_.warnings);
  for (const BatchWarning& w : r.checks.warnings) r.warning += (r.warning.empty() ? "" : " ") + w.message;
  r.by_mass = broken_share_by_mass(grains_, false);
  // The model term of the interval: Bayes weights come from a fitted p(v|l).
  const VisibilityModel* model =
      params_.bias_correction == BiasCorrection::bayes ? &params_.visibility : nullptr;
  r.by_count_corrected = broken_share_by_count(grains_, true, model);
  r.by_mass_corrected = broken_share_by_mass(grains_, true, model);
  r.bands = band_shares(grains_, params_.band_edges, params_.head_length_mm);
  r.length_histogram = length_histogram(grains_, params_.histogram_bin_mm, params_.histogram_max_mm);

  if (params_.rolling_batches > 0) {
    history_.push_back(sums);
    while (history_.size() > params_.rolling_batches) history_.pop_front();
    BatchSums pooled;
    for (const BatchSums& s : history_) {
      pooled.n += s.n;
      pooled.broken += s.broken;
      pooled.mass += s.mass;
      pooled.broken_mass += s.broken_mass;
    }
    r.rolling_batches = history_.size();
    r.rolling_singles = pooled.n;
    if (pooled.n > 0) {
      const ProportionInterval pi = binomial_interval(pooled.broken, pooled.n);
      r.rolling_broken_pct_count = pi.pct;
      r.rolling_broken_pct_count_ci95 = pi.wilson_half_width;
    }
    if (pooled.mass > 0) r.rolling_broken_pct_mass = 100.0 * pooled.broken_mass / pooled.mass;
  }

  frames_ = 0;
  counts_ = FrameObjectCounts{};
  grains_.clear();
  first_pts_ns_ = -1;
  last_pts_ns_ = -1;
  return r;
}

}  // namespace rice
