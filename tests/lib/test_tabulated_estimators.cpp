// The tabulated estimators of §5.1 on a training set small enough to build
// every table by hand.
//
// Training set (1-D), K = 2, classes A = 0 and B = 1:
//   index  0  1  2  3  4  5
//   x      0  1  3  4  6  7
//   label  A  A  A  B  B  B
// Leave-one-out neighbourhoods (nearest first; equal votes go to the nearest):
//   probe 0: 1 A (1), 2 A (3)   -> A, 2 votes, right; distinct labels [A]
//   probe 1: 0 A (1), 2 A (2)   -> A, 2 votes, right; [A]
//   probe 2: 3 B (1), 1 A (2)   -> B, 1 vote,  wrong; [B, A]: truth at rank 2
//   probe 3: 2 A (1), 4 B (2)   -> A, 1 vote,  wrong; [A, B]: truth at rank 2
//   probe 4: 5 B (1), 3 B (2)   -> B, 2 votes, right; [B]
//   probe 5: 4 B (1), 3 B (3)   -> B, 2 votes, right; [B]
// VOTINGSPLIT: v = 1: 0 right of 2; v = 2: 4 of 4.
// RANK: rank 1: 4, rank 2: 2, absent: 0. By vote: v = 1 [0, 2, 0]; v = 2 [4, 0, 0].
// CONFMAT [actual][decided]: A: [2, 1]; B: [1, 2].
// Distances 1,1,1,1,1,1,2,2,2,2,3,3; with 2 bins the edge is the 6th of 12: 2,
// so bin 0 holds d < 2, bin 1 d >= 2. Same-label neighbours: bin 0: 4 of 6;
// bin 1: 6 of 6. By vote: v = 1: bin 0 0 of 2, bin 1 2 of 2; v = 2: 4 of 4, 4 of 4.
// CONFMAT+RANK: each probe's RANK proportions (rank 1 -> 4, rank 2 -> 2,
// normalised): probes 0, 1: [1, 0]; 2: [1/3, 2/3]; 3: [2/3, 1/3]; 4, 5: [0, 1].
// Rows: A [7/3, 2/3], B [2/3, 7/3]; P(actual | c): column A [7/9, 2/9], column B [2/9, 7/9].
// CONFMAT+RANK+VOTINGSPLIT: RANK+VOTINGSPLIT proportions: probes 0, 1: [1, 0];
// 2 (v = 1, [B, A]: B 0, A 2): [1, 0]; 3 ([A, B]: A 0, B 2): [0, 1]; 4, 5: [0, 1].
// Rows: A [3, 0], B [0, 3]: the identity.
#include "knn/tabulated_estimators.h"

#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {

struct Fixture {
  KnnIndex index;
  KnnTables tables;
  Fixture() {
    LabelledVectors s;
    const double x[] = {0, 1, 3, 4, 6, 7};
    const int l[] = {0, 0, 0, 1, 1, 1};
    for (int i = 0; i < 6; ++i) s.add({x[i]}, l[i]);
    index = KnnIndex(s);
    KnnTableParams p;
    p.distance_bins = 2;
    tables = build_knn_tables(leave_one_out_neighbourhoods(index, 2), s.labels, 2, 2, p);
  }
  Posterior at(double x, KnnEstimator e) const { return tabulated_posterior(tables, e, index.find({x}, 2), 0.01); }
};

double om(double p) { return 0.99 * p + 0.005; }  // the model-failure share, C = 2

}  // namespace

TEST(TabulatedEstimators, TablesByHand) {
  const KnnTables& t = Fixture().tables;
  EXPECT_EQ(t.vote_total, (std::vector<double>{2, 4}));
  EXPECT_EQ(t.vote_correct, (std::vector<double>{0, 4}));
  EXPECT_EQ(t.rank_count, (std::vector<double>{4, 2, 0}));
  EXPECT_EQ(t.rank_by_vote, (std::vector<double>{0, 2, 0, 4, 0, 0}));
  EXPECT_EQ(t.confmat, (std::vector<double>{2, 1, 1, 2}));
  EXPECT_EQ(t.distance_edges, (std::vector<double>{2}));
  EXPECT_EQ(t.same_by_distance, (std::vector<double>{4, 6}));
  EXPECT_EQ(t.other_by_distance, (std::vector<double>{2, 0}));
  EXPECT_EQ(t.same_by_vote_distance, (std::vector<double>{0, 2, 4, 4}));
  EXPECT_EQ(t.other_by_vote_distance, (std::vector<double>{2, 0, 0, 0}));
  for (int i = 0; i < 4; ++i) {
    const double rank[] = {7.0 / 3, 2.0 / 3, 2.0 / 3, 7.0 / 3};
    const double rank_vote[] = {3, 0, 0, 3};
    EXPECT_NEAR(t.confmat_rank[i], rank[i], 1e-12) << i;
    EXPECT_NEAR(t.confmat_rank_votingsplit[i], rank_vote[i], 1e-12) << i;
  }
}

// Query 3.4: neighbours 2 A (0.4), 3 B (0.6): decided A with 1 vote, labels [A, B].
TEST(TabulatedEstimators, PosteriorsOfAQueryBetweenTheClasses) {
  const Fixture f;
  auto expect = [&](KnnEstimator e, double p_a) {
    const Posterior p = f.at(3.4, e);
    EXPECT_NEAR(p[0], om(p_a), 1e-12) << to_string(e);
    EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12) << to_string(e);
  };
  expect(KnnEstimator::votingsplit, 0.0);            // v = 1 was never right
  expect(KnnEstimator::rank, 4.0 / 6);               // A at rank 1 (4), B at rank 2 (2)
  expect(KnnEstimator::rank_votingsplit, 0.0);       // v = 1: rank 1 0, rank 2 2
  expect(KnnEstimator::confmat, 2.0 / 3);            // column A: [2, 1]
  expect(KnnEstimator::confmat_rank, 7.0 / 9 * 2 / 3 + 2.0 / 9 / 3);  // 16/27
  expect(KnnEstimator::confmat_rank_votingsplit, 0.0);  // identity on RANK+VOTINGSPLIT [0, 1]
  expect(KnnEstimator::distance, 0.5);               // both in bin 0 (s = 2/3): mean of [2/3,1/3], [1/3,2/3]
  expect(KnnEstimator::distance_votingsplit, 0.5);   // v = 1, bin 0: s = 0: mean of [0,1], [1,0]
}

// Query -1: neighbours 0 A (1, bin 0), 1 A (2, bin 1): decided A with 2 votes.
TEST(TabulatedEstimators, PosteriorsOfAQueryOutsideTheClasses) {
  const Fixture f;
  EXPECT_NEAR(f.at(-1, KnnEstimator::distance)[0], om((2.0 / 3 + 1.0) / 2), 1e-12);
  EXPECT_NEAR(f.at(-1, KnnEstimator::distance_votingsplit)[0], om(1.0), 1e-12);
  EXPECT_NEAR(f.at(-1, KnnEstimator::votingsplit)[0], om(1.0), 1e-12);
  // Only A among the neighbours: B is absent, and absence never happened.
  EXPECT_NEAR(f.at(-1, KnnEstimator::rank)[0], om(1.0), 1e-12);
  EXPECT_NEAR(f.at(-1, KnnEstimator::confmat_rank)[0], om(7.0 / 9), 1e-12);
}

TEST(TabulatedEstimators, EveryPosteriorIsAProperDistribution) {
  const Fixture f;
  for (double x : {-5.0, 0.5, 2.0, 3.5, 5.0, 6.5, 20.0})
    for (KnnEstimator e : all_knn_estimators()) {
      if (e == KnnEstimator::prop || e == KnnEstimator::wprop) continue;
      const Posterior p = f.at(x, e);
      EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);
      EXPECT_GE(p[0], 0.005 - 1e-15);
      EXPECT_GE(p[1], 0.005 - 1e-15);
    }
}

// Three classes, K = 1, each class a pair: every probe is right with one
// vote, so VOTINGSPLIT gives the decided class all of 1 - Omega.
TEST(TabulatedEstimators, ThreeClasses) {
  LabelledVectors s;
  const double x[] = {0, 1, 5, 6, 10, 11};
  for (int i = 0; i < 6; ++i) s.add({x[i]}, i / 2);
  const KnnIndex index(s);
  const KnnTables t = build_knn_tables(leave_one_out_neighbourhoods(index, 1), s.labels, 3, 1);
  const Posterior p = tabulated_posterior(t, KnnEstimator::votingsplit, index.find({4.8}, 1), 0.03);
  EXPECT_NEAR(p[1], 0.97 + 0.01, 1e-12);
  EXPECT_NEAR(p[0], 0.01, 1e-12);
  EXPECT_NEAR(p[2], 0.01, 1e-12);
}

TEST(TabulatedEstimators, RefusesWhatTheTablesCannotAnswer) {
  const Fixture f;
  EXPECT_THROW(tabulated_posterior(f.tables, KnnEstimator::prop, f.index.find({1.0}, 2)), std::invalid_argument);
  EXPECT_THROW(tabulated_posterior(f.tables, KnnEstimator::rank, f.index.find({1.0}, 3)), std::invalid_argument);
  KnnTables broken = f.tables;
  broken.confmat.pop_back();
  EXPECT_THROW(validate(broken), std::invalid_argument);
}
