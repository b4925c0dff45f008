#include "batch_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rice {

ProportionInterval binomial_interval(uint64_t k, uint64_t n) {
  if (n == 0) throw std::invalid_argument("binomial_interval: sample size n is 0");
  if (k > n) throw std::invalid_argument("binomial_interval: k (" + std::to_string(k) +
                                         ") exceeds n (" + std::to_string(n) + ")");
  ProportionInterval r;
  const double nd = static_cast<double>(n);
  const double p = static_cast<double>(k) / nd;
  r.pct = 100.0 * p;
  r.half_width = 2.0 * std::sqrt(r.pct * (100.0 - r.pct) / nd);  // §4.1, Table 4.1
  const double z = 1.959963984540054;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nd)) / (1.0 + z2 / nd);
  const double spread = z / (1.0 + z2 / nd) * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd));
  r.wilson_low = 100.0 * std::max(0.0, centre - spread);
  r.wilson_high = 100.0 * std::min(1.0, centre + spread);
  return r;
}

BatchAccumulator::BatchAccumulator(const BatchParams& params) : params_(params) {
  if (!(params.batch_seconds >= 0.0) || !std::isfinite(params.batch_seconds))
    throw std::invalid_argument("batch_seconds must be a finite number >= 0");
  if (!(params.threshold_mm > 0.0) || !std::isfinite(params.threshold_mm))
    throw std::invalid_argument("threshold_mm must be a finite number > 0");
}

void BatchAccumulator::set_threshold_mm(double threshold_mm) {
  if (threshold_mm > 0.0 && std::isfinite(threshold_mm)) params_.threshold_mm = threshold_mm;
}

void BatchAccumulator::begin_frame(int64_t pts_ns) {
  ++frames_;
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

void BatchAccumulator::add_truth(const FrameTruthCounts& t) {
  has_truth_ = true;
  truth_.singles += t.singles;
  truth_.broken += t.broken;
}

void BatchAccumulator::add_grain(double length_mm, GrainClass grain_class) {
  if (!(length_mm >= 0.0) || grain_class == GrainClass::unknown) return;
  lengths_mm_.push_back(length_mm);
  if (grain_class == GrainClass::broken) ++broken_;
}

bool BatchAccumulator::full() const {
  if (params_.batch_grains > 0 && lengths_mm_.size() >= params_.batch_grains) return true;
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
  r.measured = lengths_mm_.size();
  r.broken_count = broken_;
  r.threshold_mm = params_.threshold_mm;
  r.first_pts_ns = first_pts_ns_;
  r.last_pts_ns = last_pts_ns_;
  if (r.measured > 0) {
    r.interval = binomial_interval(broken_, r.measured);
    r.broken_pct_count = r.interval.pct;
    r.mean_length_mm =
        std::accumulate(lengths_mm_.begin(), lengths_mm_.end(), 0.0) / static_cast<double>(r.measured);
    std::vector<double>& v = lengths_mm_;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    double median = v[mid];
    if (v.size() % 2 == 0) {
      const double below = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
      median = 0.5 * (median + below);
    }
    r.median_length_mm = median;
  }
  r.has_truth = has_truth_;
  r.truth = truth_;
  if (has_truth_ && truth_.singles > 0)
    r.truth_broken_pct_count = 100.0 * static_cast<double>(truth_.broken) / static_cast<double>(truth_.singles);

  frames_ = 0;
  counts_ = FrameObjectCounts{};
  has_truth_ = false;
  truth_ = FrameTruthCounts{};
  broken_ = 0;
  lengths_mm_.clear();
  first_pts_ns_ = -1;
  last_pts_ns_ = -1;
  return r;
}

}  // namespace rice
