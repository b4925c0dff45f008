#include "batch_estimates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "wilson_interval.h"

namespace rice {

namespace {

template <typename YX>
RatioEstimate ratio_estimate(const std::vector<GrainSample>& grains, bool weighted, const VisibilityModel* model,
                             YX yx) {
  RatioEstimate r;
  double swy = 0, swx = 0, sw = 0, sww = 0, su = 0, suu = 0;
  size_t n = 0;
  for (const GrainSample& g : grains) {
    if (g.grain_class == GrainClass::unknown) continue;
    const double w = weighted ? g.weight : 1.0;
    const auto [y, x] = yx(g);
    swy += w * y;
    swx += w * x;
    sw += w;
    sww += w * w;
    su += w * x;
    suu += w * x * w * x;
    ++n;
  }
  if (n == 0 || !(swx > 0)) return r;
  const double ratio = swy / swx;
  r.pct = 100.0 * ratio;
  r.effective_n = sww > 0 ? sw * sw / sww : 0.0;
  const double kish_n = suu > 0 ? su * su / suu : 0.0;
  const auto set_wilson = [&](double plugin_variance, double model_variance) {
    const double share = std::min(1.0, std::max(0.0, ratio));
    double n_star = kish_n;
    if (share > 0.0 && share < 1.0 && plugin_variance > 0.0)
      n_star = std::min(static_cast<double>(n), share * (1.0 - share) / plugin_variance);
    if (!(n_star > 0.0)) return;
    const WilsonInterval w =
        widen_in_quadrature(wilson_interval(share, n_star), share, std::sqrt(std::max(0.0, model_variance)));
    r.wilson_low = 100.0 * w.low;
    r.wilson_high = 100.0 * w.high;
    r.wilson_half_width = 100.0 * w.half_width();
  };
  if (n < 2) {
    set_wilson(0.0, 0.0);
    return r;
  }
  double sz2 = 0;
  const bool with_model = weighted && model != nullptr;
  std::vector<double> gradient(with_model ? model->parameter_count() : 0, 0.0);  // of R, times sum w x
  std::vector<std::pair<size_t, double>> dp;
  for (const GrainSample& g : grains) {
    if (g.grain_class == GrainClass::unknown) continue;
    const double w = weighted ? g.weight : 1.0;
    const auto [y, x] = yx(g);
    const double z = w * (y - ratio * x);
    sz2 += z * z;
    if (with_model) {
      // w = 1 / p: dw/dtheta = -w^2 dp/dtheta.
      dp.clear();
      model->p_visible_gradient(g.length_mm, dp);
      for (const auto& [k, d] : dp) gradient[k] -= w * w * d * (y - ratio * x);
    }
  }
  const double nd = static_cast<double>(n);
  const double variance = nd / (nd - 1.0) * sz2 / (swx * swx);
  double model_variance = 0.0;
  if (with_model) {
    for (double& v : gradient) v /= swx;
    model_variance = model->parameter_variance(gradient);
  }
  r.sampling_half_width = 100.0 * 2.0 * std::sqrt(variance);
  r.model_half_width = 100.0 * 2.0 * std::sqrt(model_variance);
  r.half_width = 100.0 * 2.0 * std::sqrt(variance + model_variance);
  set_wilson(sz2 / (swx * swx), model_variance);
  return r;
}

bool is_broken(const GrainSample& g) { return g.grain_class == GrainClass::broken; }

}  // namespace

RatioEstimate broken_share_by_count(const std::vector<GrainSample>& grains, bool weighted,
                                    const VisibilityModel* model) {
  return ratio_estimate(grains, weighted, model,
                        [](const GrainSample& g) { return std::pair<double, double>(is_broken(g) ? 1.0 : 0.0, 1.0); });
}

RatioEstimate broken_share_by_mass(const std::vector<GrainSample>& grains, bool weighted,
                                   const VisibilityModel* model) {
  return ratio_estimate(grains, weighted, model, [](const GrainSample& g) {
    return std::pair<double, double>(is_broken(g) ? g.mass_mg : 0.0, g.mass_mg);
  });
}

BandShares band_shares(const std::vector<GrainSample>& grains, const std::vector<double>& edges,
                       double whole_length_mm) {
  for (size_t i = 0; i < edges.size(); ++i)
    if (!(edges[i] > 0.0) || (i > 0 && !(edges[i] > edges[i - 1])))
      throw std::invalid_argument("band edges must be positive and increasing");
  if (!(whole_length_mm > 0.0)) throw std::invalid_argument("band_shares: whole-kernel length must be > 0 mm");
  BandShares b;
  b.edges = edges;
  std::vector<double> count(edges.size() + 1, 0.0), mass(edges.size() + 1, 0.0);
  double total_count = 0, total_mass = 0;
  for (const GrainSample& g : grains) {
    if (g.grain_class == GrainClass::unknown) continue;
    const double rel = g.length_mm / whole_length_mm;
    const size_t band = static_cast<size_t>(std::upper_bound(edges.begin(), edges.end(), rel) - edges.begin());
    count[band] += 1.0;
    mass[band] += g.mass_mg;
    total_count += 1.0;
    total_mass += g.mass_mg;
  }
  for (size_t i = 0; i < count.size(); ++i) {
    b.pct_count.push_back(total_count > 0 ? 100.0 * count[i] / total_count : not_measured());
    b.pct_mass.push_back(total_mass > 0 ? 100.0 * mass[i] / total_mass : not_measured());
  }
  return b;
}

std::vector<uint64_t> length_histogram(const std::vector<GrainSample>& grains, double bin_mm, double max_mm) {
  if (!(bin_mm > 0.0) || !(max_mm > bin_mm)) throw std::invalid_argument("length_histogram: need 0 < bin_mm < max_mm");
  const size_t bins = static_cast<size_t>(std::ceil(max_mm / bin_mm));
  std::vector<uint64_t> h(bins, 0);
  for (const GrainSample& g : grains) {
    if (g.grain_class == GrainClass::unknown || !(g.length_mm >= 0.0)) continue;
    h[std::min(bins - 1, static_cast<size_t>(g.length_mm / bin_mm))]++;
  }
  return h;
}

uint64_t kernels_needed(double pct, double half_width_pct) {
  if (!(half_width_pct > 0.0)) throw std::invalid_argument("kernels_needed: half-width must be > 0 points");
  if (!(pct >= 0.0 && pct <= 100.0)) throw std::invalid_argument("kernels_needed: share must be in [0, 100] %");
  return static_cast<uint64_t>(std::ceil(4.0 * pct * (100.0 - pct) / (half_width_pct * half_width_pct)));
}

}  // namespace rice
