#include "cross_validation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "knn/posterior_combination.h"

namespace rice {

std::vector<int> stratified_folds(const std::vector<int>& labels, int num_classes, int folds) {
  if (folds < 2) throw std::invalid_argument("cross-validation: at least 2 folds are needed");
  if (num_classes < 1) throw std::invalid_argument("cross-validation: no classes");
  std::vector<size_t> count(static_cast<size_t>(num_classes), 0);
  for (int l : labels) {
    if (l < 0 || l >= num_classes) throw std::invalid_argument("cross-validation: label outside the classes");
    ++count[static_cast<size_t>(l)];
  }
  const size_t per_class = *std::min_element(count.begin(), count.end());
  if (per_class < static_cast<size_t>(folds))
    throw std::invalid_argument("cross-validation: the smallest class has " + std::to_string(per_class) +
                                " rows, fewer than the " + std::to_string(folds) + " folds");
  std::vector<size_t> seen(static_cast<size_t>(num_classes), 0);
  std::vector<int> fold(labels.size(), -1);
  for (size_t i = 0; i < labels.size(); ++i) {
    size_t& r = seen[static_cast<size_t>(labels[i])];
    if (r < per_class) fold[i] = static_cast<int>(r % static_cast<size_t>(folds));
    ++r;
  }
  return fold;
}

namespace {

struct Tally {
  double log_sum = 0.0;
  size_t tests = 0, correct = 0;
  std::vector<size_t> confusion;  // [truth * C + decided]
};

}  // namespace

std::vector<CrossValidationScore> cross_validate(const std::vector<LabelledVectors>& spaces,
                                                 const std::vector<std::vector<int>>& combinations,
                                                 const std::vector<KnnEstimator>& estimators,
                                                 const CrossValidationParams& params) {
  if (spaces.empty()) throw std::invalid_argument("cross-validation: no feature space");
  for (const LabelledVectors& s : spaces) {
    validate(s);
    if (s.labels != spaces.front().labels)
      throw std::invalid_argument("cross-validation: the feature spaces do not hold the same rows with the same labels");
  }
  int num_classes = 0;
  for (const LabelledVectors& s : spaces) num_classes = std::max(num_classes, s.num_classes);
  for (const auto& comb : combinations) {
    if (comb.empty()) throw std::invalid_argument("cross-validation: an empty feature combination");
    for (int f : comb)
      if (f < 0 || static_cast<size_t>(f) >= spaces.size())
        throw std::invalid_argument("cross-validation: feature index " + std::to_string(f) + " out of range");
  }
  if (estimators.empty()) throw std::invalid_argument("cross-validation: no estimator");
  const std::vector<int>& labels = spaces.front().labels;
  const std::vector<int> fold = stratified_folds(labels, num_classes, params.folds);
  const size_t c = static_cast<size_t>(num_classes);

  std::vector<Tally> tallies(combinations.size() * estimators.size());
  for (Tally& t : tallies) t.confusion.assign(c * c, 0);

  for (int f = 0; f < params.folds; ++f) {
    std::vector<KnnFeatureModel> models;
    for (const LabelledVectors& s : spaces) {
      LabelledVectors train;
      train.dim = s.dim;
      train.num_classes = num_classes;
      for (size_t i = 0; i < s.size(); ++i) {
        if (fold[i] < 0 || fold[i] == f) continue;
        train.values.insert(train.values.end(), s.row(i), s.row(i) + s.dim);
        train.labels.push_back(s.labels[i]);
      }
      models.emplace_back(train, params.model);
    }
    for (size_t i = 0; i < labels.size(); ++i) {
      if (fold[i] != f) continue;
      // posteriors[space][estimator], neighbours' labels per space.
      std::vector<std::vector<Posterior>> posteriors(spaces.size());
      std::vector<std::vector<int>> near_labels(spaces.size());
      for (size_t s = 0; s < spaces.size(); ++s) {
        const Neighbourhood nb = models[s].index().find(spaces[s].row(i), models[s].k());
        for (const Neighbour& n : nb.nearest) near_labels[s].push_back(n.label);
        for (KnnEstimator e : estimators) posteriors[s].push_back(models[s].posterior(nb, e));
      }
      for (size_t ci = 0; ci < combinations.size(); ++ci) {
        std::vector<int> tie_break;
        for (int s : combinations[ci])
          tie_break.insert(tie_break.end(), near_labels[static_cast<size_t>(s)].begin(),
                           near_labels[static_cast<size_t>(s)].end());
        for (size_t ei = 0; ei < estimators.size(); ++ei) {
          std::vector<Posterior> parts;
          for (int s : combinations[ci]) parts.push_back(posteriors[static_cast<size_t>(s)][ei]);
          const Posterior p = combine_posteriors(parts);
          const int decided = posterior_decision(p, tie_break);
          Tally& t = tallies[ci * estimators.size() + ei];
          t.log_sum += std::log(p[static_cast<size_t>(labels[i])]);
          ++t.tests;
          t.correct += decided == labels[i];
          ++t.confusion[static_cast<size_t>(labels[i]) * c + static_cast<size_t>(decided)];
        }
      }
    }
  }

  std::vector<CrossValidationScore> out;
  for (size_t ei = 0; ei < estimators.size(); ++ei) {
    for (size_t ci = 0; ci < combinations.size(); ++ci) {
      const Tally& t = tallies[ci * estimators.size() + ei];
      CrossValidationScore s;
      s.estimator = estimators[ei];
      s.features = combinations[ci];
      s.tests = t.tests;
      s.lp = t.log_sum / static_cast<double>(t.tests);
      s.acc = 100.0 * static_cast<double>(t.correct) / static_cast<double>(t.tests);
      for (size_t j = 0; j < c; ++j) {
        size_t decided_j = 0, truth_j = 0;
        for (size_t o = 0; o < c; ++o) decided_j += t.confusion[o * c + j], truth_j += t.confusion[j * c + o];
        const double hit = static_cast<double>(t.confusion[j * c + j]);
        s.pre += decided_j ? 100.0 * hit / static_cast<double>(decided_j) : 0.0;
        s.rec += truth_j ? 100.0 * hit / static_cast<double>(truth_j) : 0.0;
      }
      s.pre /= static_cast<double>(c);
      s.rec /= static_cast<double>(c);
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace rice
