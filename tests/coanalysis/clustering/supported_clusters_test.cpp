#include "partsynth/coanalysis/clustering/supported_clusters.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <random>
#include <set>

#include "partsynth/coanalysis/clustering/normalized_cuts.h"
#include "partsynth/core/error.h"

namespace partsynth {
namespace {

TEST(RequiredSupport, ShareWithFloors) {
  EXPECT_EQ(required_support(1, 0.1), 1);
  EXPECT_EQ(required_support(3, 0.1), 1);
  EXPECT_EQ(required_support(4, 0.1), 2);
  EXPECT_EQ(required_support(10, 0.1), 3);
  EXPECT_EQ(required_support(100, 0.1), 10);
  EXPECT_EQ(required_support(2000, 0.1), 200);
  EXPECT_EQ(required_support(100, 0.0), 3);
}

/// 30 shapes with 3 segments each on 3 well separated directions of the embedding, plus one
/// shape with 3 extra outlier segments near a 4th direction (a part no other shape has).
struct Embedded {
  Eigen::MatrixXd U;
  std::vector<SupportNode> nodes;
  std::vector<int> truth;
};

Embedded outlier_collection() {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.02);
  Embedded e;
  std::vector<Eigen::RowVector4d> rows;
  const auto add = [&](int axis, int shape, double share) {
    Eigen::RowVector4d r = Eigen::RowVector4d::Zero();
    r[axis] = 1;
    for (int c = 0; c < 4; ++c) r[c] += noise(rng);
    rows.push_back(r);
    e.nodes.push_back({shape, share});
    e.truth.push_back(axis);
  };
  for (int s = 0; s < 30; ++s)
    for (int a = 0; a < 3; ++a) add(a, s, 0.3);
  for (int i = 0; i < 3; ++i) add(3, 7, 0.03);
  e.U.resize(static_cast<Eigen::Index>(rows.size()), 4);
  for (size_t i = 0; i < rows.size(); ++i) e.U.row(static_cast<Eigen::Index>(i)) = rows[i];
  return e;
}

TEST(SupportedClusters, OutliersOfOneShapeDoNotTakeALabel) {
  const Embedded e = outlier_collection();
  // Plain k-means with k = 4 spends a cluster on the one shape's outliers ...
  const KMeansResult plain = kmeans(e.U, 4, {100, 10, 1});
  std::set<int> outlier_clusters;
  for (int i = 90; i < 93; ++i) outlier_clusters.insert(plain.assignment[i]);
  ASSERT_EQ(outlier_clusters.size(), 1u);
  for (int i = 0; i < 90; ++i) ASSERT_NE(plain.assignment[i], *outlier_clusters.begin());
  // ... a supported clustering gives every label to parts of many shapes.
  SupportOptions o;
  o.small_segment_share = 0;  // the outliers take part in k-means: support alone must drop them
  const Eigen::VectorXi l = supported_clusters(e.U, e.nodes, 30, 4, o, {100, 10, 1});
  ASSERT_EQ(l.size(), 93);
  std::vector<std::set<int>> shapes_of(4);
  for (int i = 0; i < 93; ++i) {
    ASSERT_GE(l[i], 0);
    ASSERT_LT(l[i], 4);
    shapes_of[static_cast<size_t>(l[i])].insert(e.nodes[static_cast<size_t>(i)].shape);
  }
  for (const auto& s : shapes_of) {
    if (!s.empty()) {
      EXPECT_GE(s.size(), static_cast<size_t>(required_support(30, o.min_shape_share)));
    }
  }
  // Segments of different true parts never share a label.
  for (int i = 0; i < 90; ++i)
    for (int j = 0; j < 90; ++j)
      if (e.truth[static_cast<size_t>(i)] != e.truth[static_cast<size_t>(j)]) {
        ASSERT_NE(l[i], l[j]);
      }
}

TEST(SupportedClusters, SmallSegmentsJoinTheNearestCluster) {
  Embedded e = outlier_collection();
  // The outliers sit next to axis 0 now, and are small: they join axis 0's cluster.
  for (int i = 90; i < 93; ++i) e.U.row(i) << 0.9, 0.1, 0, 0;
  const Eigen::VectorXi l = supported_clusters(e.U, e.nodes, 30, 3, {}, {100, 10, 1});
  for (int i = 90; i < 93; ++i) EXPECT_EQ(l[i], l[0]);
  EXPECT_NE(l[0], l[1]);
  EXPECT_NE(l[1], l[2]);
  EXPECT_THROW(supported_clusters(e.U, e.nodes, 30, 0, {}, {}), PreconditionError);
  EXPECT_THROW(supported_clusters(e.U.topRows(5), e.nodes, 30, 3, {}, {}), PreconditionError);
}

/// b blocks of m nodes, each node linked to 8 random nodes of its block (affinity 1) and one
/// node per block weakly (0.01) to the next block.
Eigen::SparseMatrix<double> block_graph(int b, int m) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, m - 1);
  std::vector<Eigen::Triplet<double>> t;
  const auto link = [&](int i, int j, double w) {
    t.emplace_back(i, j, w), t.emplace_back(j, i, w);
  };
  for (int k = 0; k < b; ++k) {
    for (int i = 0; i < m; ++i)
      for (int d = 0; d < 8; ++d) {
        const int j = pick(rng);
        if (j != i) link(k * m + i, k * m + j, 1.0);
      }
    link(k * m, ((k + 1) % b) * m + m / 2, 0.01);
  }
  Eigen::SparseMatrix<double> A(b * m, b * m);
  A.setFromTriplets(t.begin(), t.end(), [](double a, double) { return a; });
  return A;
}

TEST(LaplacianEigenvectors, SparseSolveMatchesTheDenseOne) {
  const Eigen::SparseMatrix<double> A = block_graph(4, 250);  // 1,000 nodes: above dense_limit
  NormalizedCutsOptions sparse, dense;
  dense.dense_limit = 5000;
  const SpectralEmbedding s = laplacian_eigenvectors(A, 5, sparse);
  const SpectralEmbedding d = laplacian_eigenvectors(A, 5, dense);
  ASSERT_EQ(s.eigenvalues.size(), 5);
  for (int c = 0; c < 5; ++c) EXPECT_NEAR(s.eigenvalues[c], d.eigenvalues[c], 1e-7) << c;
  // The first four eigenvectors span the same space (the blocks' indicators, nearly).
  const Eigen::MatrixXd overlap =
      d.eigenvectors.leftCols(4).transpose() * s.eigenvectors.leftCols(4);
  EXPECT_NEAR(overlap.jacobiSvd().singularValues().minCoeff(), 1.0, 1e-6);
  const NormalizedCutsResult r = normalized_cuts(A, 4, true, sparse);
  EXPECT_EQ(r.k, 4);  // the eigengap after the 4 blocks
  for (int k = 0; k < 4; ++k)
    for (int i = 1; i < 250; ++i) ASSERT_EQ(r.labels[k * 250 + i], r.labels[k * 250]);
}

}  // namespace
}  // namespace partsynth
