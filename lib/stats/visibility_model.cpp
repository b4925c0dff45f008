#include "visibility_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace rice {

namespace {
constexpr int kVisibilityModelVersion = 1;
}

double VisibilityModel::p_visible(double length_mm) const {
  double p = intercept + slope * length_mm;
  if (bin_mm > 0.0 && !bin_shares.empty()) {
    const double x = (length_mm - first_bin_centre_mm) / bin_mm;  // position in bin-centre units
    const long i = static_cast<long>(std::floor(x));
    const long n = static_cast<long>(bin_shares.size());
    auto share = [&](long k) { return k >= 0 && k < n ? bin_shares[static_cast<size_t>(k)] : NAN; };
    const double a = share(i), b = share(i + 1), t = x - static_cast<double>(i);
    if (std::isfinite(a) && std::isfinite(b))
      p = a + (b - a) * t;
    else if (std::isfinite(a) && t < 0.5)
      p = a;
    else if (std::isfinite(b) && t >= 0.5)
      p = b;
  }
  return std::clamp(p, min_probability, 1.0);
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
  if (shape == VisibilityShape::binned) {
    const long first = bins.begin()->first, last = bins.rbegin()->first;
    m.bin_mm = bin_mm;
    m.first_bin_centre_mm = (static_cast<double>(first) + 0.5) * bin_mm;
    for (long i = first; i <= last; ++i) {
      const auto it = bins.find(i);
      m.bin_shares.push_back(it != bins.end() && it->second.first >= min_bin_count
                                 ? static_cast<double>(it->second.second) / static_cast<double>(it->second.first)
                                 : NAN);
    }
  }
  return m;
}

VisibilityModel load_visibility_model(const std::string& path) {
  cv::FileStorage fs;
  bool opened = false;
  try {
    opened = fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
    throw std::runtime_error("visibility model file '" + path + "' is not a readable YAML/JSON file");
  }
  if (!opened) throw std::runtime_error("visibility model file '" + path + "' cannot be opened");
  const cv::FileNode root = fs.root();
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
  if (!root["kernels"].empty()) m.kernels = static_cast<size_t>(static_cast<double>(root["kernels"]));
  if (!root["source"].empty()) m.source = static_cast<std::string>(root["source"]);
  if (!root["bin_mm"].empty()) {
    m.bin_mm = static_cast<double>(root["bin_mm"]);
    m.first_bin_centre_mm = static_cast<double>(root["first_bin_centre_mm"]);
    for (const auto& v : root["bin_shares"]) {
      const double share = static_cast<double>(v);
      m.bin_shares.push_back(share < 0 ? NAN : share);  // -1 marks a bin without a share
    }
  }
  if (!std::isfinite(m.intercept) || !std::isfinite(m.slope) || !(m.min_probability > 0.0 && m.min_probability <= 1.0))
    throw std::runtime_error("visibility model file '" + path + "': intercept, slope must be finite and "
                             "min_probability in (0, 1]");
  return m;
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
  if (m.bin_mm > 0.0 && !m.bin_shares.empty()) {
    fs << "bin_mm" << m.bin_mm << "first_bin_centre_mm" << m.first_bin_centre_mm << "bin_shares" << "[";
    for (double v : m.bin_shares) fs << (std::isfinite(v) ? v : -1.0);
    fs << "]";
  }
}

double miles_lantuejoul_probability(double box_w, double box_h, double frame_w, double frame_h) {
  if (!(frame_w > 0 && frame_h > 0)) throw std::invalid_argument("miles_lantuejoul_probability: empty frame");
  const double fw = std::max(0.0, frame_w - box_w), fh = std::max(0.0, frame_h - box_h);
  return fw * fh / (frame_w * frame_h);
}

}  // namespace rice
