// The visibility bias of thesis §4.4: only kernels that are single and
// wholly in view are measured, and short kernels are more often both. p(v|l)
// is the probability that a kernel of length l is visible; the Bayes
// correction (eq. 4.6-4.10) divides the observed length distribution p(l|v)
// by it and renormalises.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rice {

// The linear fit of p(v|l) (eq. 4.11 and Fig. 4.20.1), clamped to
// [min_probability, 1] where it is applied: the fit is extrapolated beyond
// the lengths it was fitted on, and a probability near 0 would give a kernel
// an unbounded weight.
struct VisibilityModel {
  double intercept = 1.0;          // p(v|l) = intercept + slope * l
  double slope = 0.0;              // per mm
  double fitted_min_mm = 0.0;      // range of lengths the fit saw
  double fitted_max_mm = 0.0;
  double min_probability = 0.05;
  double coverage = 0.0;           // of the flow the fit came from (for the record)
  size_t kernels = 0;              // kernels the fit used
  std::string source;              // what the labelled data was

  // Optional binned shape (a departure from the thesis's line, measured in
  // docs/statistics.md): the visible share of each length bin, interpolated
  // linearly between bin centres; the line is used outside the bins.
  double bin_mm = 0.0;              // 0: no bins, the line only
  double first_bin_centre_mm = 0.0;
  std::vector<double> bin_shares;   // NaN for a bin with too few kernels (the line is used there)

  // The fit's own uncertainty, for the model term of the corrected interval
  // (docs/statistics.md): the labelled kernels behind each bin share (its
  // binomial variance is s (1 - s) / n) and the covariance of the line's
  // intercept and slope. All 0 in model files written before they were kept:
  // the model term is then 0.
  std::vector<double> bin_kernels;  // parallel to bin_shares; 0 where the share is NaN
  // Covariance of the bin shares (bins x bins, row-major), clustered by the
  // samples' groups (frames); empty: binomial, independent bins.
  std::vector<double> bin_share_covariance;
  double var_intercept = 0.0, cov_intercept_slope = 0.0, var_slope = 0.0;

  double p_visible(double length_mm) const;

  // The parameters theta are [intercept, slope, bin_shares...]. The partial
  // derivatives of p_visible(length_mm) with respect to them, as (index,
  // derivative) pairs appended to gradient; none where p is clamped.
  size_t parameter_count() const { return 2 + bin_shares.size(); }
  void p_visible_gradient(double length_mm, std::vector<std::pair<size_t, double>>& gradient) const;
  // g' Cov(theta) g for a dense gradient g over theta (parameter_count()
  // values): the line is a linear map of the bin shares it was fitted to, so
  // its part of g is carried onto them and the bin shares' covariance (or
  // their binomial variances) does the rest; a line-only model uses its
  // stored covariance.
  double parameter_variance(const std::vector<double>& gradient) const;
};

enum class VisibilityShape { linear, binned };

// One labelled kernel: its length and whether it was visible (single and
// complete), and the group (frame, thumbnail) it came from: kernels of one
// frame are not independent (a touching pair hides two), and the fit's
// covariance treats each group as one draw. -1: a group of its own.
struct VisibilitySample {
  VisibilitySample(double length, bool is_visible, int64_t from_group = -1)
      : length_mm(length), visible(is_visible), group(from_group) {}
  double length_mm;
  bool visible;
  int64_t group;
};

// Bins the samples by length (bin_mm wide), takes the visible share per bin
// (the estimate of p(v|l) = p(l|v) p(v) / p(l), eq. 4.11) and fits a line to
// the bin shares by least squares weighted by the bin counts. Bins with
// fewer than min_bin_count kernels are left out. Keeps the kernels per bin,
// the shares' covariance clustered by the samples' groups, and the line's
// covariance from it. Throws std::invalid_argument
// if fewer than two bins remain or bin_mm <= 0.
VisibilityModel fit_visibility_model(const std::vector<VisibilitySample>& samples, double bin_mm = 0.25,
                                     size_t min_bin_count = 20, VisibilityShape shape = VisibilityShape::linear);

// Model files (YAML, versioned). Throw std::runtime_error naming the file.
VisibilityModel load_visibility_model(const std::string& path);
void save_visibility_model(const std::string& path, const VisibilityModel& model);

// Miles-Lantuejoul (thesis eq. 2.23, generalised from a square window of side
// w and particle size l to a W x H frame and the particle's own extents): the
// probability that a particle whose bounding box is box_w x box_h pixels,
// placed uniformly at random, lies wholly inside a W x H frame:
// (W - box_w)(H - box_h) / (W H), 0 when it cannot fit.
double miles_lantuejoul_probability(double box_w_px, double box_h_px, double frame_w_px, double frame_h_px);

}  // namespace rice
