#include "neighbours.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rice {

void LabelledVectors::add(const std::vector<double>& vector, int label) {
  if (dim == 0) dim = static_cast<int>(vector.size());
  if (vector.empty() || static_cast<int>(vector.size()) != dim)
    throw std::invalid_argument("LabelledVectors: vector of size " + std::to_string(vector.size()) +
                                " in a set of dimension " + std::to_string(dim));
  if (label < 0) throw std::invalid_argument("LabelledVectors: negative class label");
  for (double v : vector)
    if (!std::isfinite(v)) throw std::invalid_argument("LabelledVectors: a feature value is not finite");
  for (double v : vector) values.push_back(static_cast<float>(v));
  labels.push_back(label);
  if (label >= num_classes) num_classes = label + 1;
}

void validate(const LabelledVectors& set) {
  if (set.dim <= 0) throw std::invalid_argument("training set: dimension must be positive");
  if (set.values.size() != set.labels.size() * static_cast<size_t>(set.dim))
    throw std::invalid_argument("training set: values and labels disagree in count");
  for (int l : set.labels)
    if (l < 0 || l >= set.num_classes)
      throw std::invalid_argument("training set: label " + std::to_string(l) + " outside [0, " +
                                  std::to_string(set.num_classes) + ")");
  for (float v : set.values)
    if (!std::isfinite(v)) throw std::invalid_argument("training set: a feature value is not finite");
}

KnnIndex::KnnIndex(const LabelledVectors& set) : dim_(set.dim), num_classes_(set.num_classes), labels_(set.labels) {
  validate(set);
  const size_t n = set.size();
  columns_.resize(n * static_cast<size_t>(dim_));
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim_; ++d) columns_[static_cast<size_t>(d) * n + i] = set.row(i)[d];
}

void KnnIndex::row(size_t i, float* out) const {
  for (int d = 0; d < dim_; ++d) out[d] = columns_[static_cast<size_t>(d) * labels_.size() + i];
}

std::vector<Neighbourhood> leave_one_out_neighbourhoods(const KnnIndex& index, int k) {
  if (k < 1 || static_cast<size_t>(k) >= index.size())
    throw std::invalid_argument("K-NN: leave-one-out with K = " + std::to_string(k) + " needs more than K (" +
                                std::to_string(index.size()) + ") training vectors");
  std::vector<Neighbourhood> out;
  out.reserve(index.size());
  std::vector<float> query(static_cast<size_t>(index.dim()));
  for (size_t i = 0; i < index.size(); ++i) {
    index.row(i, query.data());
    out.push_back(index.find(query.data(), k, static_cast<long>(i)));
  }
  return out;
}

Neighbourhood KnnIndex::find(const std::vector<double>& query, int k) const {
  if (static_cast<int>(query.size()) != dim_)
    throw std::invalid_argument("K-NN query of size " + std::to_string(query.size()) + " for a training set of " +
                                "dimension " + std::to_string(dim_));
  std::vector<float> q(query.begin(), query.end());
  return find(q.data(), k);
}

Neighbourhood KnnIndex::find(const float* query, int k, long exclude) const {
  const size_t n = labels_.size();
  const size_t candidates = n - (exclude >= 0 && static_cast<size_t>(exclude) < n ? 1 : 0);
  if (k < 1 || static_cast<size_t>(k) > candidates)
    throw std::invalid_argument("K-NN: K = " + std::to_string(k) + " needs at least that many training vectors (" +
                                std::to_string(candidates) + " available)");
  thread_local std::vector<float> squared;
  squared.assign(n, 0.0f);
  float* acc = squared.data();
  for (int d = 0; d < dim_; ++d) {
    const float* col = columns_.data() + static_cast<size_t>(d) * n;
    const float qd = query[d];
    for (size_t i = 0; i < n; ++i) {
      const float diff = col[i] - qd;
      acc[i] += diff * diff;
    }
  }
  // Insertion into a sorted top-k list; scanning by increasing index and
  // inserting after equal distances keeps the lower index first.
  std::vector<std::pair<float, uint32_t>> top;
  top.reserve(static_cast<size_t>(k) + 1);
  for (size_t i = 0; i < n; ++i) {
    if (static_cast<long>(i) == exclude) continue;
    const float d2 = acc[i];
    if (top.size() == static_cast<size_t>(k) && !(d2 < top.back().first)) continue;
    size_t pos = top.size();
    while (pos > 0 && d2 < top[pos - 1].first) --pos;
    top.insert(top.begin() + static_cast<std::ptrdiff_t>(pos), {d2, static_cast<uint32_t>(i)});
    if (top.size() > static_cast<size_t>(k)) top.pop_back();
  }

  Neighbourhood nb;
  nb.votes.assign(static_cast<size_t>(num_classes_), 0);
  nb.nearest.reserve(top.size());
  for (const auto& t : top) {
    Neighbour neighbour;
    neighbour.index = t.second;
    neighbour.label = labels_[t.second];
    neighbour.distance = std::sqrt(static_cast<double>(t.first));
    nb.nearest.push_back(neighbour);
    ++nb.votes[static_cast<size_t>(neighbour.label)];
  }
  // Most votes; among tied labels the one whose first neighbour is nearest.
  nb.predicted = nb.nearest.front().label;
  for (const Neighbour& neighbour : nb.nearest)
    if (nb.votes[static_cast<size_t>(neighbour.label)] > nb.votes[static_cast<size_t>(nb.predicted)])
      nb.predicted = neighbour.label;
  nb.top_votes = nb.votes[static_cast<size_t>(nb.predicted)];
  return nb;
}

}  // namespace rice
