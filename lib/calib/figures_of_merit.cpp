#include "figures_of_merit.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace rice {

namespace {

long long key(cv::Point2i l) { return lattice_key(l); }

DirectionMerit merit(const std::vector<PairMeasure>& pairs, bool (*keep)(PairDirection)) {
  DirectionMerit m;
  double sum_err = 0, sum_err2 = 0, sum_measured = 0, true_mm = -1;
  bool one_distance = true;
  for (const auto& p : pairs) {
    if (!keep(p.direction)) continue;
    const double e = p.measured_mm - p.true_mm;
    ++m.pairs;
    sum_err += e;
    sum_err2 += e * e;
    sum_measured += p.measured_mm;
    if (true_mm < 0)
      true_mm = p.true_mm;
    else if (std::abs(true_mm - p.true_mm) > 1e-9)
      one_distance = false;
  }
  if (m.pairs == 0) return m;
  const double mean_err = sum_err / m.pairs;
  m.true_mm = one_distance ? true_mm : 0.0;
  m.mean_mm = sum_measured / m.pairs;
  m.eps_mu_um = 1000.0 * std::abs(mean_err);
  const double var = m.pairs > 1 ? (sum_err2 - m.pairs * mean_err * mean_err) / (m.pairs - 1) : 0.0;
  m.eps_sigma_um = 1000.0 * std::sqrt(std::max(0.0, var));
  return m;
}

}  // namespace

std::vector<PairMeasure> measure_pairs(const TargetDetection& detection, const Calibration& calibration,
                                       double pair_distance_mm) {
  const double steps_real = pair_distance_mm / detection.pitch_mm;
  const int n = static_cast<int>(std::lround(steps_real));
  if (!(pair_distance_mm > 0) || n < 1 || std::abs(steps_real - n) > 1e-6)
    throw std::invalid_argument("pair_distance_mm must be a positive multiple of the target pitch (" +
                                std::to_string(detection.pitch_mm) + " mm)");
  std::unordered_map<long long, size_t> by_lattice;
  std::vector<cv::Point2d> mm(detection.points.size());
  for (size_t k = 0; k < detection.points.size(); ++k) {
    by_lattice[key(detection.points[k].lattice)] = k;
    mm[k] = calibration.to_mm(detection.points[k].image_px);
  }
  struct Offset {
    cv::Point2i step;
    PairDirection direction;
  };
  const Offset offsets[] = {{{n, 0}, PairDirection::horizontal},
                            {{0, n}, PairDirection::vertical},
                            {{n, n}, PairDirection::diagonal},
                            {{n, -n}, PairDirection::diagonal}};
  std::vector<PairMeasure> pairs;
  for (size_t k = 0; k < detection.points.size(); ++k) {
    const ControlPoint& a = detection.points[k];
    for (const auto& o : offsets) {
      const auto it = by_lattice.find(key(a.lattice + o.step));
      if (it == by_lattice.end()) continue;
      const ControlPoint& b = detection.points[it->second];
      const cv::Point2d w = b.world_mm - a.world_mm, d = mm[it->second] - mm[k];
      pairs.push_back({o.direction, a.lattice, b.lattice, std::hypot(w.x, w.y), std::hypot(d.x, d.y)});
    }
  }
  return pairs;
}

FiguresOfMerit evaluate_calibration(const TargetDetection& detection, const Calibration& calibration,
                                    double pair_distance_mm) {
  const std::vector<PairMeasure> pairs = measure_pairs(detection, calibration, pair_distance_mm);
  FiguresOfMerit f;
  f.pair_distance_mm = pair_distance_mm;
  f.horizontal = merit(pairs, [](PairDirection d) { return d == PairDirection::horizontal; });
  f.vertical = merit(pairs, [](PairDirection d) { return d == PairDirection::vertical; });
  f.orthogonal = merit(pairs, [](PairDirection d) { return d != PairDirection::diagonal; });
  f.diagonal = merit(pairs, [](PairDirection d) { return d == PairDirection::diagonal; });
  f.all = merit(pairs, [](PairDirection) { return true; });
  return f;
}

}  // namespace rice
