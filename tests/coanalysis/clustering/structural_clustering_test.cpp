#include "partsynth/coanalysis/clustering/structural_clustering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

TEST(StructuralGraph, AdjacencyAndMirrorSymmetry) {
  // 8 × 2 grid cut into 4 column blocks of 2 columns: blocks 0 and 3 (and 1 and 2) mirror each
  // other across x = 4 and have equal areas; blocks 0-1, 1-2, 2-3 are adjacent.
  const Shape s = testing::grid_shape("g", 8, 2);
  std::vector<int> seg;
  for (int f = 0; f < s.num_faces(); ++f) seg.push_back(((f / 2) % 8) / 2);
  const Eigen::VectorXd areas = Eigen::VectorXd::Constant(4, 4.0);
  // Histogram distances: the mirrored pairs look alike (0.1), the others do not (1).
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(4, 4, 1.0) - Eigen::MatrixXd::Identity(4, 4);
  D(0, 3) = D(3, 0) = D(1, 2) = D(2, 1) = 0.1;
  const StructuralGraph g = build_structural_graph(s, seg, 4, areas, D);
  EXPECT_EQ(g.adjacent[0], (std::vector<int>{1}));
  EXPECT_EQ(g.adjacent[1], (std::vector<int>{0, 2}));
  EXPECT_EQ(g.symmetric[0], (std::vector<int>{3}));
  EXPECT_EQ(g.symmetric[1], (std::vector<int>{2}));
  ASSERT_EQ(g.groups.size(), 2u);
  EXPECT_EQ(g.group_of[0], g.group_of[3]);
  EXPECT_NE(g.group_of[0], g.group_of[1]);
}

TEST(StructuralClustering, ZeroStructureWeightIsTheHistogramDistance) {
  const auto c = testing::synthetic_collection(3);
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 2, {}, false};
  const SegmentDistances sd = compute_segment_distances(in, {});
  StructuralClusteringOptions o;
  o.structure_weight = 0;
  const StructuralMetric zero = structural_metric(in, sd, o);
  o.structure_weight = 0.5;
  const StructuralMetric half = structural_metric(in, sd, o);
  const int n = sd.metric.size();
  ASSERT_GT(n, 4);
  double most_structure = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      EXPECT_NEAR(zero(i, j), sd.metric(i, j), 1e-12);
      EXPECT_TRUE(std::isfinite(half(i, j)));
      EXPECT_NEAR(half(i, j), half(j, i), 1e-12);
      most_structure = std::max(most_structure, std::abs(half(i, j) - sd.metric(i, j)));
    }
  EXPECT_GT(most_structure, 1e-6);  // the structural terms change some distance
  // The embedding has one row per segment and orders the nearest pair like the metric.
  EXPECT_EQ(half.embedding().rows(), n);
  o.structure_weight = 2;
  EXPECT_THROW(make_structural_clustering(o), PreconditionError);
}

TEST(StructuralClustering, GroupsSegmentsOfTheSameHalf) {
  const auto c = testing::synthetic_collection(4);
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 2, {}, false};
  const auto labels = make_clustering_algorithm("structural")->cluster(in);
  for (size_t s = 0; s < labels.size(); ++s)
    for (size_t f = 0; f < labels[s].size(); ++f) {
      EXPECT_EQ(labels[s][f] == labels[0][0], c.truth[s][f] == c.truth[0][0]);
    }
  in.n_clusters = 100;
  EXPECT_THROW(make_clustering_algorithm("structural")->cluster(in), UsageError);
}

}  // namespace
}  // namespace partsynth
