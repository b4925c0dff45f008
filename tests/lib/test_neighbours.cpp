#include "knn/neighbours.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {
LabelledVectors line(const std::vector<double>& x, const std::vector<int>& labels) {
  LabelledVectors s;
  for (size_t i = 0; i < x.size(); ++i) s.add({x[i]}, labels[i]);
  return s;
}
}  // namespace

TEST(Neighbours, NearestInOrderWithVotes) {
  const KnnIndex index(line({0, 1, 3, 4, 6, 7}, {0, 0, 0, 1, 1, 1}));
  const float q = 3.4f;
  const Neighbourhood nb = index.find(&q, 3);
  ASSERT_EQ(nb.nearest.size(), 3u);
  EXPECT_EQ(nb.nearest[0].index, 2u);
  EXPECT_NEAR(nb.nearest[0].distance, 0.4, 1e-6);
  EXPECT_EQ(nb.nearest[1].index, 3u);
  EXPECT_EQ(nb.nearest[2].index, 1u);  // 2.4 away, before 6 (2.6)
  EXPECT_EQ(nb.votes, (std::vector<int>{2, 1}));
  EXPECT_EQ(nb.predicted, 0);
  EXPECT_EQ(nb.top_votes, 2);
}

TEST(Neighbours, TieOfVotesGoesToTheFirstNearestNeighbour) {
  const KnnIndex index(line({0, 1, 3, 4, 6, 7}, {0, 0, 0, 1, 1, 1}));
  const float q = 3.6f;  // 4 (class 1) at 0.4, 3 (class 0) at 0.6
  const Neighbourhood nb = index.find(&q, 2);
  EXPECT_EQ(nb.predicted, 1);
  EXPECT_EQ(nb.top_votes, 1);
}

TEST(Neighbours, EqualDistancesKeepTrainingOrder) {
  const KnnIndex index(line({2, 0, 2}, {1, 0, 0}));
  const float q = 1.0f;  // all three 1 away
  const Neighbourhood nb = index.find(&q, 2);
  EXPECT_EQ(nb.nearest[0].index, 0u);
  EXPECT_EQ(nb.nearest[1].index, 1u);
}

TEST(Neighbours, LeaveOneOutSkipsTheProbe) {
  const KnnIndex index(line({0, 1, 5}, {0, 0, 1}));
  const auto loo = leave_one_out_neighbourhoods(index, 1);
  ASSERT_EQ(loo.size(), 3u);
  EXPECT_EQ(loo[0].nearest[0].index, 1u);
  EXPECT_EQ(loo[1].nearest[0].index, 0u);
  EXPECT_EQ(loo[2].nearest[0].index, 1u);
  EXPECT_THROW(leave_one_out_neighbourhoods(index, 3), std::invalid_argument);
}

TEST(Neighbours, EuclideanInSeveralDimensions) {
  LabelledVectors s;
  s.add({0, 0}, 0);
  s.add({3, 4}, 1);
  const KnnIndex index(s);
  const Neighbourhood nb = index.find(std::vector<double>{0, 0}, 2);
  EXPECT_NEAR(nb.nearest[1].distance, 5.0, 1e-6);
  EXPECT_THROW(index.find(std::vector<double>{0}, 1), std::invalid_argument);
}

TEST(Neighbours, BadInputIsRefused) {
  LabelledVectors s;
  s.add({1, 2}, 0);
  EXPECT_THROW(s.add({1}, 0), std::invalid_argument);
  EXPECT_THROW(s.add({1, NAN}, 0), std::invalid_argument);
  EXPECT_THROW(s.add({1, 2}, -1), std::invalid_argument);
  const KnnIndex index(s);
  const float q[2] = {0, 0};
  EXPECT_THROW(index.find(q, 2), std::invalid_argument);
  EXPECT_THROW(index.find(q, 0), std::invalid_argument);
  s.labels[0] = 5;
  EXPECT_THROW(KnnIndex{s}, std::invalid_argument);
}
