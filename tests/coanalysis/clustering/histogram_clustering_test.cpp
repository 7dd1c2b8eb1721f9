#include "partsynth/coanalysis/clustering/histogram_clustering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "partsynth/coanalysis/clustering/bhattacharyya_distance.h"
#include "partsynth/coanalysis/clustering/gaussian_affinity.h"
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/clustering/normalized_cuts.h"
#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

using testing::synthetic_collection;

/// Every other node as a neighbour, with the distances of D.
NeighborGraph complete_graph(const Eigen::MatrixXd& D) {
  NeighborGraph g;
  g.neighbors.resize(static_cast<size_t>(D.rows()));
  for (Eigen::Index i = 0; i < D.rows(); ++i) {
    for (Eigen::Index j = 0; j < D.cols(); ++j)
      if (j != i) g.neighbors[static_cast<size_t>(i)].push_back({static_cast<int>(j), D(i, j)});
    std::sort(g.neighbors[static_cast<size_t>(i)].begin(),
              g.neighbors[static_cast<size_t>(i)].end(),
              [](const Neighbor& a, const Neighbor& b) { return a.distance < b.distance; });
  }
  return g;
}

Eigen::MatrixXd gaussian_affinity(const Eigen::MatrixXd& D) {
  return Eigen::MatrixXd(partsynth::gaussian_affinity(complete_graph(D)));
}

Eigen::MatrixXd local_scaling_affinity(const Eigen::MatrixXd& D, int k) {
  return Eigen::MatrixXd(partsynth::local_scaling_affinity(complete_graph(D), k));
}

TEST(Bhattacharyya, KnownValues) {
  Eigen::RowVectorXd a(2), b(2), c(2);
  a << 0.5, 0.5;
  b << 1.0, 0.0;
  c << 0.0, 1.0;
  EXPECT_NEAR(bhattacharyya_distance(a, a), 0.0, 1e-12);
  EXPECT_NEAR(bhattacharyya_distance(a, b), -std::log(std::sqrt(0.5)), 1e-12);
  // Disjoint histograms: ln 0 is guarded, the distance is large but finite.
  const double d = bhattacharyya_distance(b, c);
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_NEAR(d, -std::log(1e-12), 1e-9);
}

TEST(SegmentDistances, WeightsScaleSquaredTerms) {
  SegmentHistograms H(2);
  H[0] = Eigen::MatrixXd(2, 2);
  H[0] << 0.5, 0.5, 1.0, 0.0;
  H[1] = Eigen::MatrixXd(2, 2);
  H[1] << 1.0, 0.0, 0.5, 0.5;
  const double d0 = bhattacharyya_distance(H[0].row(0), H[0].row(1));
  const Eigen::MatrixXd D = segment_distances(H, {});
  EXPECT_NEAR(D(0, 1), std::sqrt(2 * d0 * d0), 1e-12);  // eq. 4.2, equal weights
  EXPECT_NEAR(D(1, 0), D(0, 1), 0);
  EXPECT_EQ(D(0, 0), 0);
  EXPECT_NEAR(segment_distances(H, {1, 0})(0, 1), d0, 1e-12);
  EXPECT_NEAR(segment_distances(H, {4, 0})(0, 1), 2 * d0, 1e-12);
  EXPECT_THROW(segment_distances(H, {1}), PreconditionError);
  EXPECT_THROW(segment_distances(H, {1, -1}), PreconditionError);
}

TEST(GaussianAffinity, FollowsEquation43) {
  Eigen::MatrixXd D(3, 3);
  D << 0, 1, 2, 1, 0, 3, 2, 3, 0;
  const double var = 1.0;  // distances 1, 2, 3: sample variance 1
  const Eigen::MatrixXd A = gaussian_affinity(D);
  EXPECT_NEAR(A(0, 1), std::exp(-1.0 / (2 * var)), 1e-12);
  EXPECT_NEAR(A(1, 2), std::exp(-3.0 / (2 * var)), 1e-12);
  EXPECT_EQ(A(0, 0), 0);
  EXPECT_TRUE(gaussian_affinity(Eigen::MatrixXd::Constant(3, 3, 2.0)).allFinite());
  EXPECT_EQ(gaussian_affinity(Eigen::MatrixXd::Zero(1, 1)).rows(), 1);
}

TEST(LocalScalingAffinity, ScalesByKthNeighbour) {
  Eigen::MatrixXd D(3, 3);
  D << 0, 1, 2, 1, 0, 3, 2, 3, 0;
  // k = 1: sigma = (1, 1, 2), the nearest other node.
  const Eigen::MatrixXd A = local_scaling_affinity(D, 1);
  EXPECT_NEAR(A(0, 1), std::exp(-1.0 / 1.0), 1e-12);
  EXPECT_NEAR(A(0, 2), std::exp(-4.0 / 2.0), 1e-12);
  EXPECT_NEAR(A(2, 1), std::exp(-9.0 / 2.0), 1e-12);
  EXPECT_EQ(A(1, 1), 0);
  // k = 2 (and any k beyond n - 1): sigma = (2, 3, 3), the farthest.
  const Eigen::MatrixXd B = local_scaling_affinity(D, 2);
  EXPECT_NEAR(B(0, 1), std::exp(-1.0 / 6.0), 1e-12);
  EXPECT_NEAR(B(1, 2), std::exp(-9.0 / 9.0), 1e-12);
  EXPECT_TRUE(B.isApprox(local_scaling_affinity(D, 10)));
  EXPECT_TRUE(B.isApprox(B.transpose()));
  const Eigen::MatrixXd Z = local_scaling_affinity(Eigen::MatrixXd::Zero(3, 3), 7);
  EXPECT_EQ(Z(0, 1), 1.0);
  EXPECT_EQ(Z(2, 2), 0.0);
  EXPECT_EQ(local_scaling_affinity(Eigen::MatrixXd::Zero(1, 1), 7)(0, 0), 0.0);
  EXPECT_THROW(local_scaling_affinity(D, 0), PreconditionError);
}

TEST(HistogramClustering, RejectsNegativeAffinityNeighbors) {
  HistogramClusteringOptions o;
  o.affinity_neighbors = -1;
  EXPECT_THROW(make_histogram_clustering(o), PreconditionError);
}

TEST(NormalizedCuts, SeparatesBlocksAndEstimatesK) {
  // Three blocks of 3, 4, 2 nodes with strong inner and weak outer affinity.
  const int sizes[3] = {3, 4, 2};
  Eigen::MatrixXd A = Eigen::MatrixXd::Constant(9, 9, 0.01);
  int start = 0;
  for (int b = 0; b < 3; ++b) {
    A.block(start, start, sizes[b], sizes[b]).setConstant(1.0);
    start += sizes[b];
  }
  A.diagonal().setZero();
  for (bool autok : {false, true}) {
    const NormalizedCutsResult r = normalized_cuts(A, 3, autok);
    EXPECT_EQ(r.k, 3);
    start = 0;
    for (int b = 0; b < 3; ++b) {
      for (int i = 1; i < sizes[b]; ++i) {
        EXPECT_EQ(r.labels[start + i], r.labels[start]);
      }
      start += sizes[b];
    }
    EXPECT_NE(r.labels[0], r.labels[3]);
    EXPECT_NE(r.labels[3], r.labels[7]);
    EXPECT_NE(r.labels[0], r.labels[7]);
  }
  EXPECT_THROW(normalized_cuts(A, 10, false), UsageError);
  EXPECT_THROW(normalized_cuts(Eigen::MatrixXd(0, 0), 1, false), PreconditionError);
  // A node with zero affinity to everything gets a zero row, no NaN.
  Eigen::MatrixXd B = A;
  B.row(8).setZero();
  B.col(8).setZero();
  const NormalizedCutsResult r = normalized_cuts(B, 3, false);
  EXPECT_EQ(r.labels.size(), 9);
  EXPECT_TRUE(r.eigenvalues.allFinite());
}

/// Every face of the collection gets the label of its half (up to renaming).
void expect_halves(const testing::SyntheticCollection& c,
                   const std::vector<std::vector<int>>& labels) {
  ASSERT_EQ(labels.size(), c.shapes.size());
  int left = -1, right = -1;
  for (size_t s = 0; s < labels.size(); ++s) {
    ASSERT_EQ(labels[s].size(), c.truth[s].size());
    for (size_t f = 0; f < labels[s].size(); ++f) {
      int& expected = c.truth[s][f] == 0 ? left : right;
      if (expected < 0) expected = labels[s][f];
      EXPECT_EQ(labels[s][f], expected) << "shape " << s << " face " << f;
    }
  }
  EXPECT_NE(left, right);
}

TEST(HistogramClustering, GroupsSegmentsOfTheSameHalf) {
  const auto c = synthetic_collection(5);
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 2, {}, false};
  const auto algo = make_clustering_algorithm("histogram");
  EXPECT_TRUE(algo->requires_features());
  expect_halves(c, algo->cluster(in));
  in.auto_clusters = true;  // eigengap finds the two halves
  expect_halves(c, algo->cluster(in));
  // Only the informative feature, weighted: same result.
  in.auto_clusters = false;
  in.feature_weights = {2, 0, 0};
  expect_halves(c, algo->cluster(in));
}

TEST(HistogramClustering, RobustInputs) {
  auto c = synthetic_collection(3);
  const auto algo = make_clustering_algorithm("histogram");
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 20, {}, false};
  // k larger than the number of segments (12): a clear error.
  EXPECT_THROW(algo->cluster(in), UsageError);
  // Empty segments (ids without faces) are skipped.
  for (auto& seg : c.segments)
    for (int& id : seg) id = id * 10 + 5;
  in.n_clusters = 2;
  expect_halves(c, algo->cluster(in));
  // A one-face shape joins the collection.
  c.shapes.push_back(testing::grid_shape("one", 1, 1));
  c.shapes.back().mesh.F.conservativeResize(1, 3);
  c.shapes.back().labels.conservativeResize(1);
  c.shapes.back().components.conservativeResize(1);
  FaceFeatures one = c.features[0];
  one.values = c.features[0].values.topRows(1);
  c.features.push_back(one);
  c.segments.push_back({0});
  const auto labels = algo->cluster(in);
  ASSERT_EQ(labels.back().size(), 1u);
  EXPECT_GE(labels.back()[0], 0);
  // Shapes without features, or with no feature columns: clear errors, no crash.
  ClusteringInput none{&c.shapes, nullptr, &c.segments, 2, {}, false};
  EXPECT_THROW(algo->cluster(none), PreconditionError);
  std::vector<FaceFeatures> empty(c.shapes.size());
  for (size_t s = 0; s < empty.size(); ++s) empty[s].values.resize(c.shapes[s].num_faces(), 0);
  none.features = &empty;
  EXPECT_THROW(algo->cluster(none), UsageError);
  // All weights zero, wrong weight count.
  ClusteringInput zero{&c.shapes, &c.features, &c.segments, 2, {0, 0, 0}, false};
  EXPECT_THROW(algo->cluster(zero), UsageError);
  zero.feature_weights = {1, 1};
  EXPECT_THROW(algo->cluster(zero), PreconditionError);
  // Segmentation of the wrong length.
  auto bad = c.segments;
  bad[0].pop_back();
  ClusteringInput wrong{&c.shapes, &c.features, &bad, 2, {}, false};
  EXPECT_THROW(algo->cluster(wrong), PreconditionError);
}

TEST(HistogramClustering, ConstantFeaturesGiveFiniteLabels) {
  auto c = synthetic_collection(3);
  for (auto& f : c.features) f.values.setConstant(0.5);
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 3, {}, false};
  const auto labels = make_clustering_algorithm("histogram")->cluster(in);
  for (const auto& l : labels)
    for (int v : l) {
      EXPECT_GE(v, 0);
      EXPECT_LT(v, 3);
    }
}

TEST(ClusteringRegistry, NamesAndPassthrough) {
  EXPECT_EQ(clustering_algorithm_names(),
            (std::vector<std::string>{"histogram", "structural", "passthrough"}));
  EXPECT_THROW(make_clustering_algorithm("nope"), UsageError);
  const auto c = synthetic_collection(2);
  auto segs = c.segments;
  for (auto& s : segs)
    for (int& id : s) id = id * 3 + 1;  // ids 1, 4, 7, 10 -> labels 0..3
  ClusteringInput in{&c.shapes, nullptr, &segs, 0, {}, false};
  const auto algo = make_clustering_algorithm("passthrough");
  EXPECT_FALSE(algo->requires_features());
  const auto labels = algo->cluster(in);
  for (size_t s = 0; s < labels.size(); ++s)
    for (size_t f = 0; f < labels[s].size(); ++f) {
      EXPECT_EQ(labels[s][f], c.segments[s][f]);
    }
}

}  // namespace
}  // namespace partsynth
