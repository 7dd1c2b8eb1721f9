#include "partsynth/coanalysis/clustering/neighbor_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

Eigen::MatrixXd random_points(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd X(n, d);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < d; ++c) X(i, c) = g(rng);
  return X;
}

/// The k nearest other rows by brute force.
std::vector<int> nearest_by_brute_force(const Eigen::MatrixXd& X, int i, int k) {
  std::vector<int> order;
  for (int j = 0; j < X.rows(); ++j)
    if (j != i) order.push_back(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double da = (X.row(a) - X.row(i)).norm(), db = (X.row(b) - X.row(i)).norm();
    return da < db || (da == db && a < b);
  });
  order.resize(static_cast<size_t>(k));
  return order;
}

TEST(NeighborGraph, ExactWhenTheEmbeddingKeepsEveryDimension) {
  const Eigen::MatrixXd X = random_points(400, 5, 3);
  const auto dist = [&](int a, int b) { return (X.row(a) - X.row(b)).norm(); };
  NeighborSearchOptions o;
  o.neighbors = 8;
  o.candidates = 20;
  o.embedding_dims = 5;  // PCA keeps all: the k-d tree search is exact
  const NeighborGraph g = nearest_neighbors(X, dist, o);
  ASSERT_EQ(g.size(), 400);
  for (int i = 0; i < 400; ++i) {
    const auto expected = nearest_by_brute_force(X, i, 8);
    ASSERT_EQ(g.neighbors[static_cast<size_t>(i)].size(), 8u);
    for (int r = 0; r < 8; ++r) {
      EXPECT_EQ(g.neighbors[static_cast<size_t>(i)][static_cast<size_t>(r)].node,
                expected[static_cast<size_t>(r)]);
      EXPECT_NEAR(g.neighbors[static_cast<size_t>(i)][static_cast<size_t>(r)].distance,
                  dist(i, expected[static_cast<size_t>(r)]), 1e-12);
    }
  }
}

TEST(NeighborGraph, ReducedEmbeddingProposesCandidatesTheMetricRanks) {
  // Points near a 2-D plane in 12 dimensions: 2 PCA dimensions find nearly every true neighbour.
  Eigen::MatrixXd X = 0.01 * random_points(600, 12, 5);
  const Eigen::MatrixXd P = random_points(600, 2, 7);
  X.leftCols(2) += P;
  const auto dist = [&](int a, int b) { return (X.row(a) - X.row(b)).norm(); };
  NeighborSearchOptions o;
  o.neighbors = 10;
  o.candidates = 40;
  o.embedding_dims = 2;
  const NeighborGraph g = nearest_neighbors(X, dist, o);
  int hits = 0;
  for (int i = 0; i < 600; ++i) {
    const auto& list = g.neighbors[static_cast<size_t>(i)];
    ASSERT_EQ(list.size(), 10u);
    for (size_t r = 1; r < list.size(); ++r) EXPECT_LE(list[r - 1].distance, list[r].distance);
    for (const Neighbor& nb : list) {
      EXPECT_NE(nb.node, i);
      EXPECT_NEAR(nb.distance, dist(i, nb.node), 1e-12);  // exact distances, not embedded ones
    }
    const auto expected = nearest_by_brute_force(X, i, 10);
    for (const Neighbor& nb : list)
      hits += std::count(expected.begin(), expected.end(), nb.node) > 0;
  }
  EXPECT_GT(hits, 0.97 * 6000);
}

TEST(NeighborGraph, SmallGraphsEvaluateEveryPair) {
  const Eigen::MatrixXd X = random_points(6, 3, 1);
  NeighborSearchOptions o;
  o.neighbors = 30;
  o.candidates = 90;
  int calls = 0;
  const NeighborGraph g = nearest_neighbors(
      X,
      [&](int a, int b) {
        ++calls;
        return (X.row(a) - X.row(b)).norm();
      },
      o);
  EXPECT_EQ(calls, 30);  // 6 × 5 ordered pairs
  for (const auto& list : g.neighbors) EXPECT_EQ(list.size(), 5u);
  EXPECT_EQ(nearest_neighbors(
                Eigen::MatrixXd(1, 3), [](int, int) { return 0.0; }, o)
                .neighbors[0]
                .size(),
            0u);
}

TEST(NeighborGraph, RejectsBadOptions) {
  const Eigen::MatrixXd X = random_points(4, 2, 1);
  const auto d = [](int, int) { return 1.0; };
  NeighborSearchOptions o;
  o.neighbors = 0;
  EXPECT_THROW(nearest_neighbors(X, d, o), PreconditionError);
  o.neighbors = 10;
  o.candidates = 5;
  EXPECT_THROW(nearest_neighbors(X, d, o), PreconditionError);
  o.candidates = 10;
  o.embedding_dims = 0;
  EXPECT_THROW(nearest_neighbors(X, d, o), PreconditionError);
}

TEST(PrincipalProjection, KeepsTheLargestVarianceAxes) {
  Eigen::MatrixXd X = random_points(200, 3, 9);
  X.col(1) *= 10;  // the dominant axis
  X.col(2) *= 0.1;
  const Eigen::MatrixXd Y = principal_projection(X, 1);
  ASSERT_EQ(Y.cols(), 1);
  const Eigen::VectorXd c = X.col(1).array() - X.col(1).mean();
  EXPECT_GT(std::abs(Y.col(0).normalized().dot(c.normalized())), 0.99);
  EXPECT_EQ(principal_projection(X, 5).cols(), 3);
}

}  // namespace
}  // namespace partsynth
