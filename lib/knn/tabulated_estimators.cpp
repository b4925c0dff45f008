#include "tabulated_estimators.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "prop_estimator.h"

namespace rice {

namespace {

size_t idx(int a) { return static_cast<size_t>(a); }

int distance_bin(const KnnTables& t, double d) {
  return static_cast<int>(std::upper_bound(t.distance_edges.begin(), t.distance_edges.end(), d) -
                          t.distance_edges.begin());
}

void check_neighbourhood(const KnnTables& t, const Neighbourhood& nb) {
  if (static_cast<int>(nb.nearest.size()) != t.k || static_cast<int>(nb.votes.size()) != t.num_classes)
    throw std::invalid_argument("tabulated K-NN estimator: tables for K = " + std::to_string(t.k) + " and " +
                                std::to_string(t.num_classes) + " classes, neighbourhood of K = " +
                                std::to_string(nb.nearest.size()) + " and " + std::to_string(nb.votes.size()) +
                                " classes");
}

// Probability q for the decided class, the rest shared equally.
Posterior decided_share(int classes, int decided, double q) {
  if (classes == 1) return Posterior{1.0};
  Posterior p(idx(classes), (1.0 - q) / (classes - 1));
  p[idx(decided)] = q;
  return p;
}

Posterior votingsplit_proportions(const KnnTables& t, const Neighbourhood& nb) {
  const size_t v = idx(nb.top_votes - 1);
  if (t.vote_total[v] <= 0.0) return neighbour_proportions(nb);
  return decided_share(t.num_classes, nb.predicted, t.vote_correct[v] / t.vote_total[v]);
}

// Rank frequencies (K + 1 of them, the last for "absent") applied to the
// query's distinct labels.
Posterior rank_proportions_from(const KnnTables& t, const Neighbourhood& nb, const double* freq) {
  Posterior p(idx(t.num_classes), 0.0);
  std::vector<bool> present(idx(t.num_classes), false);
  int rank = 0;
  for (const Neighbour& n : nb.nearest) {
    if (present[idx(n.label)]) continue;
    present[idx(n.label)] = true;
    p[idx(n.label)] = freq[rank++];
  }
  const int absent = t.num_classes - rank;
  if (absent > 0)
    for (int j = 0; j < t.num_classes; ++j)
      if (!present[idx(j)]) p[idx(j)] = freq[t.k] / absent;
  double sum = 0.0;
  for (double v : p) sum += v;
  if (!(sum > 0.0)) return neighbour_proportions(nb);
  for (double& v : p) v /= sum;
  return p;
}

double row_sum(const double* row, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += row[i];
  return s;
}

Posterior rank_proportions(const KnnTables& t, const Neighbourhood& nb) {
  return rank_proportions_from(t, nb, t.rank_count.data());
}

Posterior rank_votingsplit_proportions(const KnnTables& t, const Neighbourhood& nb) {
  const double* row = t.rank_by_vote.data() + idx(nb.top_votes - 1) * idx(t.k + 1);
  if (!(row_sum(row, t.k + 1) > 0.0)) return rank_proportions(t, nb);
  return rank_proportions_from(t, nb, row);
}

// Mean over the neighbours of "same label with probability s".
Posterior distance_proportions(const KnnTables& t, const Neighbourhood& nb, bool by_vote) {
  const int bins = t.distance_bin_count();
  double same_all = 0.0, other_all = 0.0;
  for (int b = 0; b < bins; ++b) same_all += t.same_by_distance[idx(b)], other_all += t.other_by_distance[idx(b)];
  const double overall = same_all + other_all > 0.0 ? same_all / (same_all + other_all) : 1.0;
  Posterior p(idx(t.num_classes), 0.0);
  for (const Neighbour& n : nb.nearest) {
    const int b = distance_bin(t, n.distance);
    double same = t.same_by_distance[idx(b)], other = t.other_by_distance[idx(b)];
    if (by_vote) {
      const size_t cell = idx(nb.top_votes - 1) * idx(bins) + idx(b);
      if (t.same_by_vote_distance[cell] + t.other_by_vote_distance[cell] > 0.0)
        same = t.same_by_vote_distance[cell], other = t.other_by_vote_distance[cell];
    }
    const double s = same + other > 0.0 ? same / (same + other) : overall;
    const Posterior q = decided_share(t.num_classes, n.label, s);
    for (size_t j = 0; j < p.size(); ++j) p[j] += q[j] / static_cast<double>(nb.nearest.size());
  }
  return p;
}

Posterior confmat_proportions(const KnnTables& t, const Neighbourhood& nb) {
  const int c = t.num_classes;
  Posterior p(idx(c));
  double col = 0.0;
  for (int j = 0; j < c; ++j) col += p[idx(j)] = t.confmat[idx(j * c + nb.predicted)];
  if (!(col > 0.0)) return neighbour_proportions(nb);
  for (double& v : p) v /= col;
  return p;
}

// sum_c P(j | c) prior[c], P(j | c) from a soft confusion matrix's columns.
Posterior soft_confmat_proportions(const KnnTables& t, const std::vector<double>& matrix, const Posterior& prior) {
  const int c = t.num_classes;
  Posterior p(idx(c), 0.0);
  for (int col = 0; col < c; ++col) {
    double mass = 0.0;
    for (int j = 0; j < c; ++j) mass += matrix[idx(j * c + col)];
    for (int j = 0; j < c; ++j) {
      const double given = mass > 0.0 ? matrix[idx(j * c + col)] / mass : (j == col ? 1.0 : 0.0);
      p[idx(j)] += given * prior[idx(col)];
    }
  }
  return p;
}

void require_size(const std::vector<double>& v, size_t n, const char* name) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("K-NN tables: ") + name + " has " + std::to_string(v.size()) +
                                " entries, " + std::to_string(n) + " expected");
  for (double x : v)
    if (!(x >= 0.0)) throw std::invalid_argument(std::string("K-NN tables: ") + name + " has a negative entry");
}

}  // namespace

void validate(const KnnTables& t) {
  if (t.k < 1 || t.num_classes < 1) throw std::invalid_argument("K-NN tables: K and the class count must be >= 1");
  const size_t k = idx(t.k), c = idx(t.num_classes), bins = idx(t.distance_bin_count());
  require_size(t.vote_total, k, "vote_total");
  require_size(t.vote_correct, k, "vote_correct");
  require_size(t.rank_count, k + 1, "rank_count");
  require_size(t.rank_by_vote, k * (k + 1), "rank_by_vote");
  require_size(t.same_by_distance, bins, "same_by_distance");
  require_size(t.other_by_distance, bins, "other_by_distance");
  require_size(t.same_by_vote_distance, k * bins, "same_by_vote_distance");
  require_size(t.other_by_vote_distance, k * bins, "other_by_vote_distance");
  require_size(t.confmat, c * c, "confmat");
  require_size(t.confmat_rank, c * c, "confmat_rank");
  require_size(t.confmat_rank_votingsplit, c * c, "confmat_rank_votingsplit");
  if (!std::is_sorted(t.distance_edges.begin(), t.distance_edges.end()))
    throw std::invalid_argument("K-NN tables: distance_edges are not ascending");
}

KnnTables build_knn_tables(const std::vector<Neighbourhood>& loo, const std::vector<int>& labels, int num_classes,
                           int k, const KnnTableParams& params) {
  if (params.distance_bins < 1) throw std::invalid_argument("K-NN tables: distance_bins must be at least 1");
  if (loo.size() != labels.size() || loo.empty())
    throw std::invalid_argument("K-NN tables: one leave-one-out neighbourhood per training vector is required");
  if (k < 1 || num_classes < 1) throw std::invalid_argument("K-NN tables: K and the class count must be >= 1");
  KnnTables t;
  t.k = k;
  t.num_classes = num_classes;
  for (const Neighbourhood& nb : loo) check_neighbourhood(t, nb);

  // Distance bin edges: equal-count quantiles of every neighbour distance.
  std::vector<double> all;
  for (const Neighbourhood& nb : loo)
    for (const Neighbour& n : nb.nearest) all.push_back(n.distance);
  std::sort(all.begin(), all.end());
  for (int b = 1; b < params.distance_bins; ++b) {
    const double edge = all[all.size() * idx(b) / idx(params.distance_bins)];
    if (t.distance_edges.empty() || edge > t.distance_edges.back()) t.distance_edges.push_back(edge);
  }
  const size_t kk = idx(k), c = idx(num_classes), bins = idx(t.distance_bin_count());
  t.vote_total.assign(kk, 0.0);
  t.vote_correct.assign(kk, 0.0);
  t.rank_count.assign(kk + 1, 0.0);
  t.rank_by_vote.assign(kk * (kk + 1), 0.0);
  t.same_by_distance.assign(bins, 0.0);
  t.other_by_distance.assign(bins, 0.0);
  t.same_by_vote_distance.assign(kk * bins, 0.0);
  t.other_by_vote_distance.assign(kk * bins, 0.0);
  t.confmat.assign(c * c, 0.0);
  t.confmat_rank.assign(c * c, 0.0);
  t.confmat_rank_votingsplit.assign(c * c, 0.0);

  for (size_t i = 0; i < loo.size(); ++i) {
    const Neighbourhood& nb = loo[i];
    const int truth = labels[i];
    if (truth < 0 || truth >= num_classes) throw std::invalid_argument("K-NN tables: label outside the classes");
    const size_t v = idx(nb.top_votes - 1);
    t.vote_total[v] += 1.0;
    if (nb.predicted == truth) t.vote_correct[v] += 1.0;
    // Rank of the true label among the distinct labels, K (absent) if missing.
    std::vector<bool> seen(c, false);
    int rank = 0, truth_rank = k;
    for (const Neighbour& n : nb.nearest) {
      if (seen[idx(n.label)]) continue;
      seen[idx(n.label)] = true;
      if (n.label == truth) truth_rank = rank;
      ++rank;
    }
    t.rank_count[idx(truth_rank)] += 1.0;
    t.rank_by_vote[v * (kk + 1) + idx(truth_rank)] += 1.0;
    for (const Neighbour& n : nb.nearest) {
      const size_t b = idx(distance_bin(t, n.distance));
      const bool same = n.label == truth;
      (same ? t.same_by_distance : t.other_by_distance)[b] += 1.0;
      (same ? t.same_by_vote_distance : t.other_by_vote_distance)[v * bins + b] += 1.0;
    }
    t.confmat[idx(truth) * c + idx(nb.predicted)] += 1.0;
  }
  // The soft confusion matrices need the finished RANK tables.
  for (size_t i = 0; i < loo.size(); ++i) {
    const Posterior r = rank_proportions(t, loo[i]);
    const Posterior rv = rank_votingsplit_proportions(t, loo[i]);
    for (size_t j = 0; j < c; ++j) {
      t.confmat_rank[idx(labels[i]) * c + j] += r[j];
      t.confmat_rank_votingsplit[idx(labels[i]) * c + j] += rv[j];
    }
  }
  return t;
}

Posterior tabulated_posterior(const KnnTables& t, KnnEstimator estimator, const Neighbourhood& nb, double omega) {
  check_neighbourhood(t, nb);
  Posterior p;
  switch (estimator) {
    case KnnEstimator::votingsplit: p = votingsplit_proportions(t, nb); break;
    case KnnEstimator::rank: p = rank_proportions(t, nb); break;
    case KnnEstimator::distance: p = distance_proportions(t, nb, false); break;
    case KnnEstimator::confmat: p = confmat_proportions(t, nb); break;
    case KnnEstimator::distance_votingsplit: p = distance_proportions(t, nb, true); break;
    case KnnEstimator::rank_votingsplit: p = rank_votingsplit_proportions(t, nb); break;
    case KnnEstimator::confmat_rank: p = soft_confmat_proportions(t, t.confmat_rank, rank_proportions(t, nb)); break;
    case KnnEstimator::confmat_rank_votingsplit:
      p = soft_confmat_proportions(t, t.confmat_rank_votingsplit, rank_votingsplit_proportions(t, nb));
      break;
    case KnnEstimator::prop:
    case KnnEstimator::wprop:
      throw std::invalid_argument(std::string("tabulated_posterior: ") + to_string(estimator) +
                                  " is not a tabulated estimator");
  }
  return with_model_failure(p, omega);
}

}  // namespace rice
