// The estimates of one batch from its measured kernels: broken % by count
// and by mass (thesis §4.1, §4.5), optionally weighted against the
// visibility bias (§4.4), the breakdown into length bands relative to the
// whole-kernel length, and the length histogram.
#pragma once

#include <cstdint>
#include <vector>

#include "../core/object.h"
#include "visibility_model.h"

namespace rice {

// What a batch keeps of one measured single kernel.
struct GrainSample {
  double length_mm = 0.0;
  double width_mm = not_measured();  // for the scale and mixed-lot checks (batch_warnings.h)
  double area_mm2 = 0.0;
  GrainClass grain_class = GrainClass::unknown;
  bool by_length_rule = false;  // the class is the length rule's at its frame's tau: the batch re-decides it
                                // at the batch's tau, so that one batch uses one threshold
  double bbox_width_px = 0.0;   // for the Miles-Lantuejoul edge term
  double bbox_height_px = 0.0;
  double mass_mg = 0.0;         // filled in by the batch from its mass model
  double weight = 1.0;          // 1 / probability of being seen; 1 without correction
};

// A ratio estimate sum(w y) / sum(w x) in percent, with its 95 % half-width:
// two standard errors (as the thesis's §4.1 formula) from the linearised
// variance of a ratio estimator, n/(n-1) sum(w_i (y_i - R x_i))^2 / (sum w x)^2.
// For unit weights and x = 1 it is the §4.1 binomial half-width up to n/(n-1).
//
// With the weights w = 1 / p(v|l) of a fitted visibility model, the estimate
// also moves with the fit's errors: the model term, by the delta method,
// Var_model = g' Cov(theta) g with g_k = dR/dtheta_k
//           = -sum w_i^2 (dp(l_i)/dtheta_k) (y_i - R x_i) / sum w x
// (theta: the model's line and bin shares, VisibilityModel::parameter_variance).
// half_width is then 2 sqrt(Var_sampling + Var_model) (docs/statistics.md).
//
// The reported interval (wilson_*) is a Wilson score interval on the
// effective sample size n* = R (1 - R) / Var_plugin (Korn and Graubard 1998),
// Var_plugin = sum(w_i (y_i - R x_i))^2 / (sum w x)^2, which is n itself for
// unit weights and counts; at R = 0 or 1, where that is undefined, Kish's
// (sum u)^2 / sum u^2 with u = w x. Each side is then widened in quadrature
// by the model term 1.96 sqrt(Var_model) (wilson_interval.h).
struct RatioEstimate {
  double pct = not_measured();
  double half_width = not_measured();           // 2 sqrt(sampling + model variance)
  double sampling_half_width = not_measured();  // 2 sqrt(sampling variance): the batch's own kernels
  double model_half_width = 0.0;                // 2 sqrt(model variance): 0 without a model
  double effective_n = 0.0;                     // Kish's (sum w)^2 / sum w^2
  double wilson_low = not_measured();           // percent: the interval the batch line reports
  double wilson_high = not_measured();
  double wilson_half_width = not_measured();    // (wilson_high - wilson_low) / 2: the line's ..._ci95
};

// Broken share by count: y = broken, x = 1, weighted. With model (the p(v|l)
// the weights came from), the interval carries the model term.
RatioEstimate broken_share_by_count(const std::vector<GrainSample>& grains, bool weighted,
                                    const VisibilityModel* model = nullptr);
// Broken share by mass: y = mass if broken, x = mass, weighted.
RatioEstimate broken_share_by_mass(const std::vector<GrainSample>& grains, bool weighted,
                                   const VisibilityModel* model = nullptr);

// Shares (percent, unweighted) of kernels, by count and by mass, in the
// bands [0, e1), [e1, e2), ..., [ek, inf) of length / whole_length_mm.
// Edges must be increasing and positive; throws std::invalid_argument.
struct BandShares {
  std::vector<double> edges;      // fractions of the whole-kernel length
  std::vector<double> pct_count;  // edges.size() + 1 values
  std::vector<double> pct_mass;
};
BandShares band_shares(const std::vector<GrainSample>& grains, const std::vector<double>& edges,
                       double whole_length_mm);

// Counts of lengths in bins of bin_mm from 0; the last bin also holds every
// longer kernel (max_mm caps the histogram's extent).
std::vector<uint64_t> length_histogram(const std::vector<GrainSample>& grains, double bin_mm, double max_mm);

// Kernels needed for a 95 % half-width of half_width_pct points at a broken
// share of pct percent: 4 pct (100 - pct) / half_width^2 (§4.1, Table 4.1).
uint64_t kernels_needed(double pct, double half_width_pct);

}  // namespace rice
