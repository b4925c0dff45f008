#include "lattice_scale_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rice {

namespace {

long long key(int x, int y) { return lattice_key({x, y}); }
long long key(cv::Point2i l) { return lattice_key(l); }

}  // namespace

constexpr double kMaxNodeOffsetPx = 1e6;

LatticeScaleModel::LatticeScaleModel(std::vector<LatticeNode> nodes, double pitch_mm, const LatticeScaleParams& params)
    : nodes_(std::move(nodes)), pitch_mm_(pitch_mm), params_(params) {
  if (nodes_.size() < 4) throw std::invalid_argument("LSE/SLSE needs at least 4 lattice nodes");
  if (!(pitch_mm > 0) || !std::isfinite(pitch_mm)) throw std::invalid_argument("LSE/SLSE pitch must be > 0");
  double step_sum = 0;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const LatticeNode& n = nodes_[k];
    if (!by_lattice_.emplace(key(n.lattice), k).second)
      throw std::invalid_argument("LSE/SLSE: lattice node (" + std::to_string(n.lattice.x) + ", " +
                                  std::to_string(n.lattice.y) + ") given twice");
    // Image vectors per lattice step, as columns: px per lattice step; mm per
    // px = pitch * inverse.
    const cv::Matx22d px_per_step(n.col_step_px.x, n.row_step_px.x, n.col_step_px.y, n.row_step_px.y);
    const double det = cv::determinant(px_per_step);
    if (!std::isfinite(det) || std::abs(det) < 1e-9 || !std::isfinite(n.image_px.x) || !std::isfinite(n.image_px.y))
      throw std::invalid_argument("LSE/SLSE: degenerate steps at a lattice node");
    // Nodes are dots of a frame (at most 32767 px a side): far beyond, the cell index below overflows.
    if (std::abs(n.image_px.x) > kMaxNodeOffsetPx || std::abs(n.image_px.y) > kMaxNodeOffsetPx)
      throw std::invalid_argument("LSE/SLSE: a lattice node lies more than 1e6 px outside the frame");
    mm_per_px_.push_back(px_per_step.inv() * pitch_mm);
    step_sum += std::hypot(n.col_step_px.x, n.col_step_px.y);
  }
  cell_px_ = std::max(1.0, step_sum / static_cast<double>(nodes_.size()));
  for (size_t k = 0; k < nodes_.size(); ++k)
    cells_[key(static_cast<int>(std::floor(nodes_[k].image_px.x / cell_px_)),
               static_cast<int>(std::floor(nodes_[k].image_px.y / cell_px_)))]
        .push_back(k);
}

LatticeScaleModel LatticeScaleModel::fit(const TargetDetection& detection, const LatticeScaleParams& params) {
  if (detection.points.size() < 4) throw std::invalid_argument("LSE/SLSE needs at least 4 control points");
  if (params.smoothed && (params.kernel_size < 3 || params.kernel_size % 2 == 0 || !(params.sigma > 0)))
    throw std::invalid_argument("SLSE kernel size must be odd and >= 3, and sigma > 0");
  std::unordered_map<long long, size_t> at;
  for (size_t k = 0; k < detection.points.size(); ++k) at[key(detection.points[k].lattice)] = k;
  auto find = [&](cv::Point2i l) -> const ControlPoint* {
    const auto it = at.find(key(l));
    return it == at.end() ? nullptr : &detection.points[it->second];
  };
  // The scale estimates: central differences where both neighbours are there,
  // one-sided otherwise.
  struct Steps {
    cv::Point2d col, row;
    bool has_col = false, has_row = false;
  };
  std::vector<Steps> steps(detection.points.size());
  for (size_t k = 0; k < detection.points.size(); ++k) {
    const ControlPoint& c = detection.points[k];
    for (int axis = 0; axis < 2; ++axis) {
      const cv::Point2i d = axis == 0 ? cv::Point2i(1, 0) : cv::Point2i(0, 1);
      const ControlPoint* next = find(c.lattice + d);
      const ControlPoint* prev = find(c.lattice - d);
      cv::Point2d v;
      bool ok = true;
      if (next && prev)
        v = (next->image_px - prev->image_px) * 0.5;
      else if (next)
        v = next->image_px - c.image_px;
      else if (prev)
        v = c.image_px - prev->image_px;
      else
        ok = false;
      (axis == 0 ? steps[k].col : steps[k].row) = v;
      (axis == 0 ? steps[k].has_col : steps[k].has_row) = ok;
    }
  }
  // SLSE: Gaussian over the lattice, renormalised over the nodes present
  // (§3.1.3).
  std::vector<LatticeNode> nodes;
  const int half = params.kernel_size / 2;
  for (size_t k = 0; k < detection.points.size(); ++k) {
    const ControlPoint& c = detection.points[k];
    LatticeNode n{c.lattice, c.image_px, c.world_mm, steps[k].col, steps[k].row};
    if (params.smoothed || !steps[k].has_col || !steps[k].has_row) {
      // Smoothing window (for LSE only to fill a missing direction from the
      // nearest neighbours).
      const int h = params.smoothed ? half : 1;
      cv::Point2d col(0, 0), row(0, 0);
      double wc = 0, wr = 0;
      for (int dy = -h; dy <= h; ++dy)
        for (int dx = -h; dx <= h; ++dx) {
          const auto it = at.find(key(c.lattice + cv::Point2i(dx, dy)));
          if (it == at.end()) continue;
          const double w = params.smoothed ? std::exp(-(dx * dx + dy * dy) / (2 * params.sigma * params.sigma)) : 1.0;
          const Steps& s = steps[it->second];
          if (s.has_col) col += s.col * w, wc += w;
          if (s.has_row) row += s.row * w, wr += w;
        }
      if (params.smoothed || !steps[k].has_col) n.col_step_px = wc > 0 ? col * (1.0 / wc) : cv::Point2d();
      if (params.smoothed || !steps[k].has_row) n.row_step_px = wr > 0 ? row * (1.0 / wr) : cv::Point2d();
      if (wc == 0 || wr == 0) continue;  // an isolated point: no scale estimate in one direction
    }
    nodes.push_back(n);
  }
  return LatticeScaleModel(std::move(nodes), detection.pitch_mm, params);
}

size_t LatticeScaleModel::nearest(cv::Point2d px) const {
  const int cx = static_cast<int>(std::floor(px.x / cell_px_)), cy = static_cast<int>(std::floor(px.y / cell_px_));
  size_t best = 0;
  double best_d2 = std::numeric_limits<double>::max();
  bool found = false;
  // Rings of cells outwards until a node is found and no nearer one can be in
  // the next ring.
  for (int ring = 0; ring < 100000; ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y)
      for (int x = cx - ring; x <= cx + ring; ++x) {
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
        const auto it = cells_.find(key(x, y));
        if (it == cells_.end()) continue;
        for (size_t k : it->second) {
          const cv::Point2d d = nodes_[k].image_px - px;
          const double d2 = d.dot(d);
          if (d2 < best_d2) best_d2 = d2, best = k, found = true;
        }
      }
    if (found && std::sqrt(best_d2) <= ring * cell_px_) break;
    if (ring > 4 && found && cells_.size() < static_cast<size_t>((2 * ring + 1) * (2 * ring + 1))) {
      // Far outside the lattice: a full scan is cheaper than more rings.
      for (size_t k = 0; k < nodes_.size(); ++k) {
        const cv::Point2d d = nodes_[k].image_px - px;
        if (d.dot(d) < best_d2) best_d2 = d.dot(d), best = k;
      }
      break;
    }
  }
  return best;
}

cv::Point2d LatticeScaleModel::predict(size_t k, cv::Point2d px) const {
  return nodes_[k].world_mm + mm_per_px_[k] * (px - nodes_[k].image_px);
}

cv::Point2d LatticeScaleModel::lattice_offset(size_t k, cv::Point2d px) const {
  return mm_per_px_[k] * (px - nodes_[k].image_px) * (1.0 / pitch_mm_);
}

cv::Point2d LatticeScaleModel::to_mm(cv::Point2d px) const {
  const size_t c = nearest(px);
  if (!params_.interpolate) return predict(c, px);
  // World and lattice axes coincide (W = lattice * pitch), so the lattice
  // offset is the world offset / pitch.
  const cv::Point2d t = lattice_offset(c, px);
  const int i0 = nodes_[c].lattice.x + static_cast<int>(std::floor(t.x));
  const int j0 = nodes_[c].lattice.y + static_cast<int>(std::floor(t.y));
  const double fx = t.x - std::floor(t.x), fy = t.y - std::floor(t.y);
  cv::Point2d sum(0, 0);
  double weight = 0;
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      const auto it = by_lattice_.find(key(i0 + dx, j0 + dy));
      if (it == by_lattice_.end()) continue;
      const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      sum += predict(it->second, px) * w;
      weight += w;
    }
  if (weight < 1e-9) return predict(c, px);
  return sum * (1.0 / weight);
}

}  // namespace rice
