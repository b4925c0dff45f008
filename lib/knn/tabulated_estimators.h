// The thesis's tabulated K-NN posterior estimators (§5.1): statistics of how
// the K-NN classifier fares on the training set itself, gathered by
// leave-one-out (each training vector is a probe, classified by its K nearest
// among the others), then looked up for an unseen query.
//
// The thesis describes the tables in words only; the definitions here (their
// reading of §5.1.1-5.1.5) are:
//  VOTINGSPLIT  by the probe's top vote count v (1..K), how often the K-NN
//               decision was right: q_v. Posterior: q_v for the decided class,
//               (1 - q_v) shared equally by the others.
//  RANK         the distinct labels of the K neighbours in order of their
//               nearest member; how often the true label was at rank r
//               (1..K) or absent. Posterior: the query's rank-r label gets the
//               frequency of rank r, absent classes share the "absent"
//               frequency equally, then normalised.
//  DISTANCE     neighbour distances quantised into bins (edges at equal-count
//               quantiles of all leave-one-out neighbour distances); per bin,
//               how often a neighbour at that distance had the probe's label:
//               s_b. Posterior: the mean over the K neighbours of (s_b for
//               the neighbour's label, (1 - s_b) shared by the other classes).
//  CONFMAT      confusion matrix M[actual][decided]; posterior: the column of
//               the query's decision, normalised (P(actual | decided)).
//  DISTANCE+VOTINGSPLIT  s by (vote count, distance bin).
//  RANK+VOTINGSPLIT      the rank frequencies by vote count.
//  CONFMAT+RANK (+VOTINGSPLIT)  the confusion matrix accumulates each
//               probe's RANK (RANK+VOTINGSPLIT) posterior instead of +1 in its
//               decided column; the query's posterior is sum_c P(j | c) p_c
//               with p its own RANK (RANK+VOTINGSPLIT) posterior.
// A cell with no statistics falls back: VOTINGSPLIT, RANK and CONFMAT to the
// neighbour proportions K_i(j)/K, the two-way tables to their one-way table,
// a DISTANCE bin to the overall share of same-label neighbours, an empty
// CONFMAT+RANK column to trusting that class. Every posterior then gets the
// model-failure share Omega (§5.1.6), so it sums to 1 and has no zeros.
#pragma once

#include <vector>

#include "estimator_kind.h"
#include "neighbours.h"
#include "posterior.h"

namespace rice {

struct KnnTableParams {
  int distance_bins = 10;  // DISTANCE quantisation (no thesis value)
};

struct KnnTables {
  int k = 0;
  int num_classes = 0;
  std::vector<double> vote_total;    // [v - 1], v = 1..K: probes whose decision had v votes
  std::vector<double> vote_correct;  // [v - 1]: of those, decided right
  std::vector<double> rank_count;    // [r - 1], r = 1..K: true label at rank r; [K]: absent
  std::vector<double> rank_by_vote;  // [(v - 1) * (K + 1) + r - 1]
  std::vector<double> distance_edges;         // inner bin edges, ascending, unique (bins = size + 1)
  std::vector<double> same_by_distance;       // [bin]: neighbours with the probe's label
  std::vector<double> other_by_distance;      // [bin]: neighbours with another label
  std::vector<double> same_by_vote_distance;  // [(v - 1) * bins + bin]
  std::vector<double> other_by_vote_distance;
  std::vector<double> confmat;                   // [actual * C + decided], counts
  std::vector<double> confmat_rank;              // [actual * C + c], accumulated RANK posteriors
  std::vector<double> confmat_rank_votingsplit;  // [actual * C + c], accumulated RANK+VOTINGSPLIT posteriors

  int distance_bin_count() const { return static_cast<int>(distance_edges.size()) + 1; }
};

// Builds the tables from the leave-one-out neighbourhoods of the training set
// (leave_one_out_neighbourhoods) and the training labels. Throws
// std::invalid_argument for mismatched sizes, a neighbourhood of another K,
// or distance_bins < 1.
KnnTables build_knn_tables(const std::vector<Neighbourhood>& loo_neighbourhoods, const std::vector<int>& labels,
                           int num_classes, int k, const KnnTableParams& params = {});

// Checks that every table has the size K and C require (for tables read from
// a file). Throws std::invalid_argument naming the table otherwise.
void validate(const KnnTables& tables);

// The posterior of a tabulated estimator for a query's neighbourhood (found
// with the tables' K). Throws std::invalid_argument for PROP or WPROP (not
// tabulated), or a neighbourhood whose K or class count differ from the tables'.
Posterior tabulated_posterior(const KnnTables& tables, KnnEstimator estimator, const Neighbourhood& neighbourhood,
                              double omega = kModelFailureOmega);

}  // namespace rice
