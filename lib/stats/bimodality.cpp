#include "bimodality.h"

#include <algorithm>
#include <cmath>

namespace rice {

namespace {
double normal_density(double x, double mean, double sd) {
  const double u = (x - mean) / sd;
  return std::exp(-0.5 * u * u) / sd;  // the common 1/sqrt(2 pi) cancels in the responsibilities
}
}  // namespace

TwoComponentFit fit_two_components(const std::vector<double>& values, int max_iterations, size_t bins) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  TwoComponentFit fit;
  fit.n = v.size();
  if (v.size() < 4) return fit;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  // Start: the split of the sorted values with the least within-group sum of squares.
  std::vector<double> prefix(n + 1, 0.0), prefix2(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) {
    prefix[i + 1] = prefix[i] + v[i];
    prefix2[i + 1] = prefix2[i] + v[i] * v[i];
  }
  const auto within = [&](size_t a, size_t b) {  // sum of squares of v[a, b)
    const double m = static_cast<double>(b - a);
    const double s = prefix[b] - prefix[a];
    return prefix2[b] - prefix2[a] - s * s / m;
  };
  size_t split = n / 2;
  double best = within(0, split) + within(split, n);
  for (size_t k = 2; k + 2 <= n; ++k) {
    const double ss = within(0, k) + within(k, n);
    if (ss < best) {
      best = ss;
      split = k;
    }
  }
  const double total_mean = prefix[n] / static_cast<double>(n);
  const double total_var = std::max(0.0, prefix2[n] / static_cast<double>(n) - total_mean * total_mean);
  if (!(total_var > 0.0)) return fit;
  const double var_floor = 1e-4 * total_var;  // no component collapses onto one value
  const auto group = [&](size_t a, size_t b, double& mean, double& var) {
    const double m = static_cast<double>(b - a);
    mean = (prefix[b] - prefix[a]) / m;
    var = std::max(var_floor, (prefix2[b] - prefix2[a]) / m - mean * mean);
  };
  double m1, v1, m2, v2;
  group(0, split, m1, v1);
  group(split, n, m2, v2);
  double w1 = static_cast<double>(split) / static_cast<double>(n);
  // The points EM runs over: every value (count 1), or for a large sample the
  // values gathered into bins of a 1/bins share of their range, each bin at
  // its values' mean with their count and their sum of squares about it (the
  // M step's variances stay exact; only the responsibilities are taken at
  // the bin's mean). With count 1 and no spread the arithmetic below is that
  // of EM on the values themselves, operation for operation.
  struct Point {
    double value, count, spread;  // spread: the sum of squares about value
  };
  std::vector<Point> points;
  if (bins == 0 || n <= 2 * bins) {
    points.reserve(n);
    for (double x : v) points.push_back({x, 1.0, 0.0});
  } else {
    const double width = (v[n - 1] - v[0]) / static_cast<double>(bins);
    for (size_t a = 0; a < n;) {
      const size_t bin = std::min(static_cast<size_t>((v[a] - v[0]) / width), bins - 1);
      size_t b = a + 1;
      while (b < n && std::min(static_cast<size_t>((v[b] - v[0]) / width), bins - 1) == bin) ++b;
      double mean = 0.0;
      for (size_t i = a; i < b; ++i) mean += v[i];
      mean /= static_cast<double>(b - a);
      double spread = 0.0;
      for (size_t i = a; i < b; ++i) spread += (v[i] - mean) * (v[i] - mean);
      points.push_back({mean, static_cast<double>(b - a), spread});
      a = b;
    }
  }
  const double total = static_cast<double>(n);
  std::vector<double> r(points.size());
  double previous_log_likelihood = -INFINITY;
  for (int it = 0; it < max_iterations; ++it) {
    // E step.
    double log_likelihood = 0.0;
    const double s1 = std::sqrt(v1), s2 = std::sqrt(v2);
    for (size_t i = 0; i < points.size(); ++i) {
      const double x = points[i].value;
      const double a = w1 * normal_density(x, m1, s1), b = (1.0 - w1) * normal_density(x, m2, s2);
      const double sum = a + b;
      r[i] = sum > 0.0 ? a / sum : (std::abs(x - m1) < std::abs(x - m2) ? 1.0 : 0.0);
      log_likelihood += points[i].count * std::log(std::max(sum, 1e-300));
    }
    // M step.
    double r_sum = 0.0, r_x = 0.0, q_x = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double c = points[i].count, x = points[i].value;
      r_sum += r[i] * c;
      r_x += r[i] * x * c;
      q_x += (1.0 - r[i]) * x * c;
    }
    const double q_sum = total - r_sum;
    if (r_sum < 1e-9 || q_sum < 1e-9) break;  // one component emptied: keep the last fit
    m1 = r_x / r_sum;
    m2 = q_x / q_sum;
    double r_v = 0.0, q_v = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double c = points[i].count, x = points[i].value, spread = points[i].spread;
      r_v += r[i] * (x - m1) * (x - m1) * c + r[i] * spread;
      q_v += (1.0 - r[i]) * (x - m2) * (x - m2) * c + (1.0 - r[i]) * spread;
    }
    v1 = std::max(var_floor, r_v / r_sum);
    v2 = std::max(var_floor, q_v / q_sum);
    w1 = r_sum / total;
    if (std::abs(log_likelihood - previous_log_likelihood) < 1e-9 * std::abs(log_likelihood)) break;
    previous_log_likelihood = log_likelihood;
  }
  if (m1 > m2) {
    std::swap(m1, m2);
    std::swap(v1, v2);
    w1 = 1.0 - w1;
  }
  fit.mean_low = m1;
  fit.sd_low = std::sqrt(v1);
  fit.mean_high = m2;
  fit.sd_high = std::sqrt(v2);
  fit.weight_low = w1;
  fit.ashman_d = std::sqrt(2.0) * (m2 - m1) / std::sqrt(v1 + v2);
  return fit;
}

}  // namespace rice
