#include "visibility_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "../io/checked_file_node.h"

namespace rice {

namespace {
constexpr int kVisibilityModelVersion = 1;
constexpr size_t kMaxVisibilityBins = 10000;  // 0.01 mm bins over 100 mm: far more than any fit makes
}

namespace {

// p(v|l) before the clamp, and its partial derivatives with respect to
// [intercept, slope, bin_shares...] when gradient is not null.
double unclamped_p_visible(const VisibilityModel& m, double length_mm,
                           std::vector<std::pair<size_t, double>>* gradient) {
  if (m.bin_mm > 0.0 && !m.bin_shares.empty()) {
    const double x = (length_mm - m.first_bin_centre_mm) / m.bin_mm;  // position in bin-centre units
    const long n = static_cast<long>(m.bin_shares.size());
    // Outside the bins (or a length that is no number): the line, below.
    const long i = x > -2.0 && x < static_cast<double>(n) + 1.0 ? static_cast<long>(std::floor(x)) : -2;
    auto share = [&](long k) { return k >= 0 && k < n ? m.bin_shares[static_cast<size_t>(k)] : NAN; };
    const double a = share(i), b = share(i + 1), t = x - static_cast<double>(i);
    if (std::isfinite(a) && std::isfinite(b)) {
      if (gradient) {
        gradient->emplace_back(2 + static_cast<size_t>(i), 1.0 - t);
        gradient->emplace_back(3 + static_cast<size_t>(i), t);
      }
      return a + (b - a) * t;
    }
    if (std::isfinite(a) && t < 0.5) {
      if (gradient) gradient->emplace_back(2 + static_cast<size_t>(i), 1.0);
      return a;
    }
    if (std::isfinite(b) && t >= 0.5) {
      if (gradient) gradient->emplace_back(3 + static_cast<size_t>(i), 1.0);
      return b;
    }
  }
  if (gradient) {
    gradient->emplace_back(0, 1.0);
    gradient->emplace_back(1, length_mm);
  }
  return m.intercept + m.slope * length_mm;
}

// Binomial variance of a bin share from its kernels.
double share_variance(double share, double kernels) {
  return kernels > 0 && std::isfinite(share) ? share * (1.0 - share) / kernels : 0.0;
}

// The weighted least-squares line through the bin shares (weights: kernels n,
// y = share, x = bin centre) is linear in the shares: (intercept, slope) =
// sum_b L_b s_b with L_b = A^-1 (1, x_b)' n_b, A = sum n (1, x)(1, x)'.
struct LineMap {
  std::vector<double> l0, l1;  // L_b for intercept and slope; 0 for bins without a share
  bool valid = false;
};

LineMap line_map(const std::vector<double>& xs, const std::vector<double>& ns, const std::vector<double>& shares) {
  LineMap lm;
  double a00 = 0, a01 = 0, a11 = 0;
  for (size_t b = 0; b < xs.size(); ++b) {
    if (!(ns[b] > 0) || !std::isfinite(shares[b])) continue;
    a00 += ns[b], a01 += ns[b] * xs[b], a11 += ns[b] * xs[b] * xs[b];
  }
  const double det = a00 * a11 - a01 * a01;
  lm.l0.assign(xs.size(), 0.0);
  lm.l1.assign(xs.size(), 0.0);
  if (!(det > 0)) return lm;
  const double i00 = a11 / det, i01 = -a01 / det, i11 = a00 / det;
  for (size_t b = 0; b < xs.size(); ++b) {
    if (!(ns[b] > 0) || !std::isfinite(shares[b])) continue;
    lm.l0[b] = (i00 + i01 * xs[b]) * ns[b];
    lm.l1[b] = (i01 + i11 * xs[b]) * ns[b];
  }
  lm.valid = true;
  return lm;
}

// Covariance of the bin shares (B x B, row-major). Kernels of one group
// (frame) are not independent (a touching pair hides two kernels; a crowded
// frame hides more of every length), so it is the cluster (sandwich) form
// sum_groups e_a e_b / (n_a n_b), e_b = visible_b - s_b n_b of the
// group; ungrouped samples are groups of one, which gives the binomial
// s (1 - s) / n on the diagonal.
std::vector<double> share_covariance(const std::vector<VisibilitySample>& samples, double bin_mm, long first,
                                     const std::vector<double>& ns, const std::vector<double>& shares) {
  const size_t nb = shares.size();
  std::vector<double> cov(nb * nb, 0.0);
  std::map<int64_t, std::map<size_t, double>> residuals;  // group -> bin -> e
  for (const VisibilitySample& s : samples) {
    if (!(s.length_mm >= 0.0) || !std::isfinite(s.length_mm)) continue;
    const long i = static_cast<long>(std::floor(s.length_mm / bin_mm)) - first;
    if (i < 0 || i >= static_cast<long>(nb) || !std::isfinite(shares[static_cast<size_t>(i)])) continue;
    const size_t b = static_cast<size_t>(i);
    const double e = (s.visible ? 1.0 : 0.0) - shares[b];
    if (s.group < 0) {
      cov[b * nb + b] += e * e;
    } else {
      residuals[s.group][b] += e;
    }
  }
  for (const auto& [group, es] : residuals)
    for (const auto& [a, ea] : es)
      for (const auto& [b, eb] : es) cov[a * nb + b] += ea * eb;
  for (size_t a = 0; a < nb; ++a)
    for (size_t b = 0; b < nb; ++b) cov[a * nb + b] = ns[a] > 0 && ns[b] > 0 ? cov[a * nb + b] / (ns[a] * ns[b]) : 0.0;
  return cov;
}

// g' C g for a dense gradient over [intercept, slope, shares...]: the line's
// part is carried onto the shares it was fitted to (g_b + g_0 L0_b + g_1 L1_b).
double gradient_variance(const std::vector<double>& g, const LineMap& lm, const std::vector<double>& cov) {
  const size_t nb = lm.l0.size();
  std::vector<double> ge(nb);
  for (size_t b = 0; b < nb; ++b) ge[b] = (2 + b < g.size() ? g[2 + b] : 0.0) + g[0] * lm.l0[b] + g[1] * lm.l1[b];
  double v = 0;
  for (size_t a = 0; a < nb; ++a) {
    if (ge[a] == 0.0) continue;
    for (size_t b = 0; b < nb; ++b) v += ge[a] * cov[a * nb + b] * ge[b];
  }
  return v;
}

}  // namespace

double VisibilityModel::p_visible(double length_mm) const {
  return std::clamp(unclamped_p_visible(*this, length_mm, nullptr), min_probability, 1.0);
}

void VisibilityModel::p_visible_gradient(double length_mm, std::vector<std::pair<size_t, double>>& gradient) const {
  std::vector<std::pair<size_t, double>> g;
  const double p = unclamped_p_visible(*this, length_mm, &g);
  if (p < min_probability || p > 1.0) return;  // clamped: p does not move with the parameters
  gradient.insert(gradient.end(), g.begin(), g.end());
}

double VisibilityModel::parameter_variance(const std::vector<double>& g) const {
  if (g.size() != parameter_count())
    throw std::invalid_argument("VisibilityModel::parameter_variance: gradient has " + std::to_string(g.size()) +
                                " values, the model " + std::to_string(parameter_count()) + " parameters");
  const size_t nb = bin_shares.size();
  if (nb > 0 && bin_kernels.size() == nb) {
    std::vector<double> xs(nb), cov = bin_share_covariance;
    for (size_t b = 0; b < nb; ++b) xs[b] = first_bin_centre_mm + static_cast<double>(b) * bin_mm;
    if (cov.size() != nb * nb) {  // no covariance kept: binomial, independent bins
      cov.assign(nb * nb, 0.0);
      for (size_t b = 0; b < nb; ++b) cov[b * nb + b] = share_variance(bin_shares[b], bin_kernels[b]);
    }
    return std::max(0.0, gradient_variance(g, line_map(xs, bin_kernels, bin_shares), cov));
  }
  // The line alone.
  return std::max(0.0, g[0] * g[0] * var_intercept + 2.0 * g[0] * g[1] * cov_intercept_slope +
                           g[1] * g[1] * var_slope);
}

VisibilityModel fit_visibility_model(const std::vector<VisibilitySample>& samples, double bin_mm,
                                     size_t min_bin_count, VisibilityShape shape) {
  if (!(bin_mm > 0.0)) throw std::invalid_argument("fit_visibility_model: bin width must be > 0 mm");
  std::map<long, std::pair<size_t, size_t>> bins;  // bin index -> (all, visible)
  double lo = INFINITY, hi = -INFINITY;
  for (const VisibilitySample& s : samples) {
    if (!(s.length_mm >= 0.0) || !std::isfinite(s.length_mm)) continue;
    auto& b = bins[static_cast<long>(std::floor(s.length_mm / bin_mm))];
    b.first++;
    b.second += s.visible;
  }
  // Weighted least squares of the bin shares on the bin centres.
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  size_t used_bins = 0, kernels = 0;
  for (const auto& [index, counts] : bins) {
    if (counts.first < min_bin_count) continue;
    const double x = (static_cast<double>(index) + 0.5) * bin_mm;
    const double y = static_cast<double>(counts.second) / static_cast<double>(counts.first);
    const double w = static_cast<double>(counts.first);
    sw += w;
    sx += w * x;
    sy += w * y;
    sxx += w * x * x;
    sxy += w * x * y;
    lo = std::min(lo, x - bin_mm / 2);
    hi = std::max(hi, x + bin_mm / 2);
    ++used_bins;
    kernels += counts.first;
  }
  if (used_bins < 2)
    throw std::invalid_argument("fit_visibility_model: fewer than two length bins hold " +
                                std::to_string(min_bin_count) + " kernels; more labelled kernels are needed");
  const double denom = sw * sxx - sx * sx;
  VisibilityModel m;
  m.slope = (sw * sxy - sx * sy) / denom;
  m.intercept = (sy - m.slope * sx) / sw;
  m.fitted_min_mm = lo;
  m.fitted_max_mm = hi;
  m.kernels = kernels;
  // The fit's uncertainty over every bin from the first to the last.
  const long first = bins.begin()->first, last = bins.rbegin()->first;
  std::vector<double> xs, ns, shares;
  for (long i = first; i <= last; ++i) {
    const auto it = bins.find(i);
    const bool used = it != bins.end() && it->second.first >= min_bin_count;
    xs.push_back((static_cast<double>(i) + 0.5) * bin_mm);
    ns.push_back(used ? static_cast<double>(it->second.first) : 0.0);
    shares.push_back(used ? static_cast<double>(it->second.second) / static_cast<double>(it->second.first) : NAN);
  }
  const std::vector<double> cov = share_covariance(samples, bin_mm, first, ns, shares);
  const LineMap lm = line_map(xs, ns, shares);
  m.var_intercept = gradient_variance({1.0, 0.0}, lm, cov);
  m.var_slope = gradient_variance({0.0, 1.0}, lm, cov);
  m.cov_intercept_slope = 0.5 * (gradient_variance({1.0, 1.0}, lm, cov) - m.var_intercept - m.var_slope);
  if (shape == VisibilityShape::binned) {
    m.bin_mm = bin_mm;
    m.first_bin_centre_mm = xs.front();
    m.bin_shares = shares;
    m.bin_kernels = ns;
    m.bin_share_covariance = cov;
  }
  return m;
}

namespace {

VisibilityModel read_visibility_model(const cv::FileNode& root, const std::string& path) {
  if (root["version"].empty() || static_cast<int>(root["version"]) != kVisibilityModelVersion)
    throw std::runtime_error("visibility model file '" + path +
                             "': expected version: " + std::to_string(kVisibilityModelVersion));
  for (const char* key : {"intercept", "slope"})
    if (root[key].empty()) throw std::runtime_error("visibility model file '" + path + "': missing '" + key + "'");
  VisibilityModel m;
  m.intercept = static_cast<double>(root["intercept"]);
  m.slope = static_cast<double>(root["slope"]);
  if (!root["fitted_min_mm"].empty()) m.fitted_min_mm = static_cast<double>(root["fitted_min_mm"]);
  if (!root["fitted_max_mm"].empty()) m.fitted_max_mm = static_cast<double>(root["fitted_max_mm"]);
  if (!root["min_probability"].empty()) m.min_probability = static_cast<double>(root["min_probability"]);
  if (!root["coverage"].empty()) m.coverage = static_cast<double>(root["coverage"]);
  if (!root["kernels"].empty()) {
    const double kernels = static_cast<double>(root["kernels"]);
    if (!(kernels >= 0.0 && kernels <= 1e15))  // a count; a larger double does not fit size_t
      throw std::runtime_error("visibility model file '" + path + "': 'kernels' must be a count >= 0");
    m.kernels = static_cast<size_t>(kernels);
  }
  if (!root["source"].empty()) m.source = static_cast<std::string>(root["source"]);
  if (!root["bin_mm"].empty()) {
    m.bin_mm = static_cast<double>(root["bin_mm"]);
    m.first_bin_centre_mm = static_cast<double>(root["first_bin_centre_mm"]);
    for (const auto& v : root["bin_shares"]) {
      const double share = static_cast<double>(v);
      m.bin_shares.push_back(share < 0 ? NAN : share);  // -1 marks a bin without a share
    }
    for (const auto& v : root["bin_kernels"]) m.bin_kernels.push_back(static_cast<double>(v));
    if (!m.bin_kernels.empty() && m.bin_kernels.size() != m.bin_shares.size())
      throw std::runtime_error("visibility model file '" + path + "': bin_kernels and bin_shares differ in length");
    if (!root["bin_share_covariance"].empty()) {
      cv::Mat c = read_checked_matrix(root["bin_share_covariance"], "bin_share_covariance");
      const int nb = static_cast<int>(m.bin_shares.size());
      if (c.rows != nb || c.cols != nb || c.channels() != 1)
        throw std::runtime_error("visibility model file '" + path +
                                 "': bin_share_covariance must be a bins x bins matrix");
      c.convertTo(c, CV_64F);
      m.bin_share_covariance.assign(c.begin<double>(), c.end<double>());
    }
  }
  if (!root["var_intercept"].empty()) m.var_intercept = static_cast<double>(root["var_intercept"]);
  if (!root["cov_intercept_slope"].empty()) m.cov_intercept_slope = static_cast<double>(root["cov_intercept_slope"]);
  if (!root["var_slope"].empty()) m.var_slope = static_cast<double>(root["var_slope"]);
  if (!std::isfinite(m.intercept) || !std::isfinite(m.slope) || !(m.min_probability > 0.0 && m.min_probability <= 1.0))
    throw std::runtime_error("visibility model file '" + path + "': intercept, slope must be finite and "
                             "min_probability in (0, 1]");
  const auto bad = [&](const std::string& what) {
    return std::runtime_error("visibility model file '" + path + "': " + what);
  };
  for (double v : {m.var_intercept, m.var_slope, m.cov_intercept_slope})
    if (!std::isfinite(v)) throw bad("var_intercept, var_slope and cov_intercept_slope must be finite");
  if (!m.bin_shares.empty() || !root["bin_mm"].empty()) {
    if (!(m.bin_mm >= 1e-3 && m.bin_mm <= 100.0) || !std::isfinite(m.first_bin_centre_mm))
      throw bad("bin_mm must be a width in mm in [0.001, 100] and first_bin_centre_mm a number");
    if (m.bin_shares.size() > kMaxVisibilityBins)
      throw bad(std::to_string(m.bin_shares.size()) + " bins, more than " + std::to_string(kMaxVisibilityBins));
    for (double share : m.bin_shares)
      if (!std::isnan(share) && !(share >= 0.0 && share <= 1.0))
        throw bad("bin_shares must be shares in [0, 1] (-1 for a bin without one)");
    for (double n : m.bin_kernels)
      if (!(n >= 0.0 && std::isfinite(n))) throw bad("bin_kernels must be counts >= 0");
    for (double c : m.bin_share_covariance)
      if (!std::isfinite(c)) throw bad("bin_share_covariance must hold numbers only");
  }
  return m;
}

}  // namespace

VisibilityModel load_visibility_model(const std::string& path) {
  if (const std::string problem = yaml_text_problem(path); !problem.empty())
    throw std::runtime_error("visibility model file '" + path + "': " + problem);
  cv::FileStorage fs;
  bool opened = false;
  try {
    opened = fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception&) {  // cv::Exception, and std::length_error from some broken keys
    throw std::runtime_error("visibility model file '" + path + "' is not a readable YAML/JSON file");
  }
  if (!opened) throw std::runtime_error("visibility model file '" + path + "' cannot be opened");
  try {
    return read_visibility_model(fs.root(), path);
  } catch (const cv::Exception& e) {  // a node read as what it is not (the top level not a map, ...)
    throw std::runtime_error("visibility model file '" + path + "' is not a visibility model: " + e.err);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("visibility model file '", 0) == 0) throw;
    throw std::runtime_error("visibility model file '" + path + "': " + what);  // read_checked_matrix
  }
}

void save_visibility_model(const std::string& path, const VisibilityModel& m) {
  cv::FileStorage fs;
  bool opened = false;
  try {
    opened = fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception&) {
  }
  if (!opened) throw std::runtime_error("visibility model file '" + path + "' cannot be written");
  fs << "version" << kVisibilityModelVersion;
  fs << "meaning" << "p(v|l) = intercept + slope * length_mm, clamped to [min_probability, 1] (thesis eq. 4.11)";
  fs << "intercept" << m.intercept << "slope" << m.slope;
  fs << "fitted_min_mm" << m.fitted_min_mm << "fitted_max_mm" << m.fitted_max_mm;
  fs << "min_probability" << m.min_probability << "coverage" << m.coverage;
  fs << "kernels" << static_cast<double>(m.kernels) << "source" << m.source;
  fs << "var_intercept" << m.var_intercept << "cov_intercept_slope" << m.cov_intercept_slope << "var_slope"
     << m.var_slope;
  if (m.bin_mm > 0.0 && !m.bin_shares.empty()) {
    fs << "bin_mm" << m.bin_mm << "first_bin_centre_mm" << m.first_bin_centre_mm << "bin_shares" << "[";
    for (double v : m.bin_shares) fs << (std::isfinite(v) ? v : -1.0);
    fs << "]";
    if (m.bin_kernels.size() == m.bin_shares.size()) {
      fs << "bin_kernels" << "[";
      for (double v : m.bin_kernels) fs << v;
      fs << "]";
    }
    const int nb = static_cast<int>(m.bin_shares.size());
    if (m.bin_share_covariance.size() == m.bin_shares.size() * m.bin_shares.size())
      fs << "bin_share_covariance" << cv::Mat(nb, nb, CV_64F, const_cast<double*>(m.bin_share_covariance.data()));
  }
}

double miles_lantuejoul_probability(double box_w, double box_h, double frame_w, double frame_h) {
  if (!(frame_w > 0 && frame_h > 0)) throw std::invalid_argument("miles_lantuejoul_probability: empty frame");
  const double fw = std::max(0.0, frame_w - box_w), fh = std::max(0.0, frame_h - box_h);
  return fw * fh / (frame_w * frame_h);
}

}  // namespace rice
