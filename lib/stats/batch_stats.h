// Batch statistics of §4.1: broken % by count over a batch of measured
// single kernels, with its 95 % sampling interval.
#pragma once

#include <cstdint>
#include <vector>

#include "../core/object.h"

namespace rice {

struct BatchParams {
  uint64_t batch_grains = 25000;  // close a batch once it holds this many measured singles (0: no count limit)
  double batch_seconds = 0.0;     // close a batch once its frames span this long (0: no time limit)
  double threshold_mm = 4.95;     // tau of the length rule, reported with each batch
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

// Ground truth of a simulated frame: kernels the simulator marks single and
// complete, and how many of them are broken.
struct FrameTruthCounts {
  uint64_t singles = 0;
  uint64_t broken = 0;
};

// 95 % interval of a binomial proportion, in percentage points.
struct ProportionInterval {
  double pct = 0.0;          // 100 k / n
  double half_width = 0.0;   // §4.1: 2 sqrt(B (100 - B) / n), the thesis's Table 4.1 figure
  double wilson_low = 0.0;   // Wilson score interval (z = 1.96): stays inside [0, 100]
  double wilson_high = 0.0;  // and is honest for small n or B near 0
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
  double threshold_mm = 0.0;
  int64_t first_pts_ns = -1;    // -1: unknown
  int64_t last_pts_ns = -1;
  bool has_truth = false;       // the stream carried simulator truth
  FrameTruthCounts truth;
  double truth_broken_pct_count = not_measured();
};

// Gathers frames into batches. Batches hold whole frames: a batch closes at the
// end of the frame in which it reached batch_grains or batch_seconds.
class BatchAccumulator {
 public:
  // Throws std::invalid_argument for a negative batch_seconds or non-positive threshold.
  explicit BatchAccumulator(const BatchParams& params);

  // The tau in force (reported with the batch); ignored unless finite and > 0.
  void set_threshold_mm(double threshold_mm);
  void begin_frame(int64_t pts_ns);
  void add_counts(const FrameObjectCounts& counts);
  void add_truth(const FrameTruthCounts& truth);
  // A measured single kernel; lengths that are NaN or negative are ignored
  // and counted nowhere (the caller should not pass unmeasured kernels).
  void add_grain(double length_mm, GrainClass grain_class);

  bool empty() const { return frames_ == 0; }
  bool full() const;
  // Closes the current batch and starts the next; partial marks an early close (EOS).
  BatchReport close_batch(bool partial);
  uint64_t batches_closed() const { return batch_index_; }

 private:
  BatchParams params_;
  uint64_t batch_index_ = 0;
  uint64_t frames_ = 0;
  FrameObjectCounts counts_;
  bool has_truth_ = false;
  FrameTruthCounts truth_;
  uint64_t broken_ = 0;
  std::vector<double> lengths_mm_;
  int64_t first_pts_ns_ = -1;
  int64_t last_pts_ns_ = -1;
};

}  // namespace rice
