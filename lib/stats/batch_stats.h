// Batch statistics of thesis §4.1, §4.4 and §4.5: broken % by count and by
// mass over a batch of measured single kernels, with 95 % intervals, the
// visibility-bias correction, length bands of the standards, the length
// histogram and a rolling figure over the last batches.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "../core/object.h"
#include "batch_estimates.h"
#include "batch_warnings.h"
#include "mass_model.h"
#include "visibility_model.h"

namespace rice {

enum class BiasCorrection {
  none,              // the thesis's field trial found no correction best (chapter 6)
  bayes,             // eq. 4.6-4.10 with a fitted p(v|l) (eq. 4.11)
  miles_lantuejoul,  // eq. 2.23: the frame-edge term only, from each kernel's extents
};
const char* to_string(BiasCorrection correction);

struct BatchParams {
  uint64_t batch_grains = 25000;  // close a batch once it holds this many measured singles (0: no count limit)
  double batch_seconds = 0.0;     // close a batch once its frames span this long (0: no time limit)
  double threshold_mm = 4.95;     // tau of the length rule, reported with each batch
  double head_length_mm = 6.6;    // whole-kernel length the bands are relative to
  MassModel mass_model;           // eq. 4.12, Table 4.10 "All" by default
  BiasCorrection bias_correction = BiasCorrection::none;
  VisibilityModel visibility;     // p(v|l), used by BiasCorrection::bayes
  std::vector<double> band_edges = {0.25, 0.5, 0.75};  // fractions of the whole-kernel length
  double histogram_bin_mm = 0.25;
  double histogram_max_mm = 12.0;
  size_t rolling_batches = 10;           // the rolling figure pools the last N batches (0: off)
  double target_half_width_pct = 1.34;   // warn when a batch is too small for this (Table 4.1: 2,000 kernels at 10 %)
  BatchWarningParams warnings;           // the thresholds of the batch warnings (batch_warnings.h)
};

// Counts of one frame's objects by status (what the batch saw, not only what it measured).
struct FrameObjectCounts {
  uint64_t objects = 0;
  uint64_t singles = 0;
  uint64_t touching = 0;
  uint64_t edge = 0;
  uint64_t clump = 0;
  uint64_t dust = 0;
};

// 95 % interval of a binomial proportion, in percentage points.
struct ProportionInterval {
  double pct = 0.0;          // 100 k / n
  double half_width = 0.0;   // §4.1: 2 sqrt(B (100 - B) / n), the thesis's Table 4.1 figure (not reported)
  double wilson_low = 0.0;   // Wilson score interval (z = 1.96): stays inside [0, 100]
  double wilson_high = 0.0;  // and is honest for small n or B near 0
  double wilson_half_width = 0.0;  // (wilson_high - wilson_low) / 2: the reported ..._ci95
};

// Throws std::invalid_argument when n == 0 or k > n.
ProportionInterval binomial_interval(uint64_t k, uint64_t n);

struct BatchReport {
  uint64_t batch = 0;           // 0-based batch index
  bool partial = false;         // closed by end of stream before reaching its size
  uint64_t frames = 0;
  FrameObjectCounts counts;     // objects by status over the batch
  uint64_t measured = 0;        // singles with a length and a class (the sample)
  uint64_t broken_count = 0;
  double broken_pct_count = not_measured();
  ProportionInterval interval;  // valid when measured > 0
  double mean_length_mm = not_measured();
  double median_length_mm = not_measured();
  double threshold_mm = 0.0;    // the one tau of the batch: length-rule classes are re-decided with it
  double head_length_mm = 0.0;
  bool head_length_settled = true;  // false: head-length-auto had not settled when the batch closed (EOS)
  // The single-kernel (LWC) limits in force when the batch closed, and
  // whether they were learned from the flow (ricesingles limits=learned); 0 unknown.
  double singles_max_length_mm = 0.0;
  double singles_max_width_mm = 0.0;
  bool singles_limits_learned = false;
  int64_t first_pts_ns = -1;    // -1: unknown
  int64_t last_pts_ns = -1;

  // By mass (§4.5).
  MassModelKind mass_model = MassModelKind::both;
  RatioEstimate by_mass;
  double mass_mg = 0.0;         // total estimated mass of the measured kernels

  // Visibility-bias correction (§4.4); equal to the uncorrected figures with none.
  BiasCorrection bias_correction = BiasCorrection::none;
  RatioEstimate by_count_corrected;
  RatioEstimate by_mass_corrected;

  BandShares bands;
  double histogram_bin_mm = 0.0;
  std::vector<uint64_t> length_histogram;

  // Pooled over this and up to rolling_batches - 1 batches before it.
  uint64_t rolling_batches = 0;
  uint64_t rolling_singles = 0;
  double rolling_broken_pct_count = not_measured();
  double rolling_broken_pct_count_ci95 = not_measured();
  double rolling_broken_pct_mass = not_measured();

  uint64_t kernels_needed = 0;  // for target_half_width_pct at this batch's broken % (Table 4.1)
  BatchChecks checks;           // the warnings, and the figures they were decided on
  std::string warning;          // the warnings' sentences in one string; empty when there are none
};

// Gathers frames into batches. Batches hold whole frames: a batch closes at the
// end of the frame in which it reached batch_grains or batch_seconds.
class BatchAccumulator {
 public:
  // Throws std::invalid_argument for nonsense parameters, naming them.
  explicit BatchAccumulator(const BatchParams& params);

  // The tau and whole-kernel length in force; ignored unless finite and > 0.
  // A batch reports the last ones set before it closed, and re-decides the
  // kernels classified by the length rule (GrainSample::by_length_rule) with
  // that tau.
  void set_threshold_mm(double threshold_mm);
  void set_head_length_mm(double head_length_mm);
  // Whether the head length in force has settled (head-length-auto has seen
  // enough kernels; always true for a fixed one). While it has not, no batch
  // closes: the kernels are held in the batch in progress until the head
  // length settles, then counted with the settled tau.
  void set_head_length_settled(bool settled) { head_length_settled_ = settled; }
  // The single-kernel limits in force (reported with the batch, not used by it).
  void set_singles_limits(double max_length_mm, double max_width_mm, bool learned) {
    singles_max_length_mm_ = max_length_mm;
    singles_max_width_mm_ = max_width_mm;
    singles_limits_learned_ = learned;
  }
  // Frame size in pixels, for the Miles-Lantuejoul term.
  void begin_frame(int64_t pts_ns, int frame_width_px = 0, int frame_height_px = 0);
  void add_counts(const FrameObjectCounts& counts);
  // A measured single kernel; kernels with an unknown class or a length that
  // is NaN or negative are ignored.
  void add_grain(GrainSample grain);
  void add_grain(double length_mm, GrainClass grain_class) {
    GrainSample g;
    g.length_mm = length_mm;
    g.grain_class = grain_class;
    add_grain(g);
  }

  bool empty() const { return frames_ == 0; }
  // The measured kernels the batch now filling counts so far (those add_grain kept).
  uint64_t grains_in_batch() const { return grains_.size(); }
  bool full() const;
  // Closes the current batch and starts the next; partial marks an early close (EOS).
  BatchReport close_batch(bool partial);
  uint64_t batches_closed() const { return batch_index_; }

 private:
  struct BatchSums {
    uint64_t n = 0, broken = 0;
    double mass = 0.0, broken_mass = 0.0;
  };
  BatchParams params_;
  bool head_length_settled_ = true;
  double singles_max_length_mm_ = 0.0, singles_max_width_mm_ = 0.0;
  bool singles_limits_learned_ = false;
  uint64_t batch_index_ = 0;
  uint64_t frames_ = 0;
  int frame_width_px_ = 0, frame_height_px_ = 0;
  FrameObjectCounts counts_;
  std::vector<GrainSample> grains_;
  int64_t first_pts_ns_ = -1;
  int64_t last_pts_ns_ = -1;
  std::deque<BatchSums> history_;
};

}  // namespace rice
