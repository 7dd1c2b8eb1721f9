// geometry/dual_graph: exact counts, lengths and angles on tiny meshes.
#include "partsynth/geometry/dual_graph.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"

namespace partsynth {
namespace {

using testing::box_mesh;
using testing::folded_pair;

TEST(DualGraph, CubeHas18EdgesTwelveRidgesSixFlatDiagonals) {
  const Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1));
  const DualGraph g = dual_graph(m.V, m.F);
  ASSERT_EQ(g.num_faces, 12);
  ASSERT_EQ(g.edges.size(), 18u);
  int ridges = 0, flat = 0;
  for (const DualEdge& e : g.edges) {
    EXPECT_LT(e.f0, e.f1);
    EXPECT_FALSE(e.concave);
    if (std::abs(e.angle - std::numbers::pi / 2) < 1e-12) {
      ++ridges;
      EXPECT_NEAR(e.length, 2.0, 1e-12);
    } else {
      ++flat;
      EXPECT_NEAR(e.angle, 0.0, 1e-12);
      EXPECT_NEAR(e.length, 2.0 * std::sqrt(2.0), 1e-12);
    }
  }
  EXPECT_EQ(ridges, 12);
  EXPECT_EQ(flat, 6);
  for (int f = 0; f < 12; ++f) EXPECT_EQ(g.incident[f].size(), 3u);
  int count = 0;
  dual_components(g, &count);
  EXPECT_EQ(count, 1);
}

TEST(DualGraph, FoldedPairUpIsConcaveDownIsConvex) {
  for (double beta : {std::numbers::pi / 3, -std::numbers::pi / 3, 0.25, -2.5}) {
    const Mesh m = folded_pair(beta);
    const DualGraph g = dual_graph(m.V, m.F);
    ASSERT_EQ(g.edges.size(), 1u);
    const DualEdge& e = g.edges[0];
    EXPECT_EQ(e.f0, 0);
    EXPECT_EQ(e.f1, 1);
    EXPECT_EQ(e.v0, 0);
    EXPECT_EQ(e.v1, 1);
    EXPECT_NEAR(e.length, 1.0, 1e-15);
    EXPECT_NEAR(e.angle, std::abs(beta), 1e-12) << beta;
    EXPECT_EQ(e.concave, beta > 0) << beta;
  }
}

TEST(DualGraph, FlatPairAndFlippedOrientationGiveAngleZero) {
  Mesh m = folded_pair(0.0);
  EXPECT_NEAR(dual_graph(m.V, m.F).edges[0].angle, 0.0, 1e-12);
  m.F.row(1) << 0, 3, 1;  // inconsistently wound neighbour: same fold
  const DualGraph g = dual_graph(m.V, m.F);
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_NEAR(g.edges[0].angle, 0.0, 1e-12);
  Mesh up = folded_pair(0.5);
  up.F.row(1) << 0, 3, 1;
  const DualGraph gu = dual_graph(up.V, up.F);
  EXPECT_NEAR(gu.edges[0].angle, 0.5, 1e-12);
  EXPECT_TRUE(gu.edges[0].concave);
}

TEST(DualGraph, NonManifoldEdgeConnectsAllFacesPairwise) {
  // Three fins on the edge (0,0,0)-(0,1,0).
  Mesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 0, 1, 0, 1, 0, 0, -1, 0, 0, 0, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 1, 4;
  const DualGraph g = dual_graph(m.V, m.F);
  ASSERT_EQ(g.edges.size(), 3u);
  EXPECT_EQ(g.edges[0].f0, 0);
  EXPECT_EQ(g.edges[0].f1, 1);
  EXPECT_EQ(g.edges[1].f0, 0);
  EXPECT_EQ(g.edges[1].f1, 2);
  EXPECT_EQ(g.edges[2].f0, 1);
  EXPECT_EQ(g.edges[2].f1, 2);
  for (const DualEdge& e : g.edges) {
    EXPECT_TRUE(std::isfinite(e.angle));
    EXPECT_NEAR(e.length, 1.0, 1e-15);
  }
}

TEST(DualGraph, DegenerateFacesAndBoundariesAreSafe) {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0;
  m.F.resize(3, 3);
  m.F << 0, 1, 2,  // zero area (collinear)
      0, 1, 3,     // shares edge 0-1 with the degenerate face
      3, 3, 1;     // repeated vertex: edge 3-1 shared with face 1, edge 3-3 ignored
  const DualGraph g = dual_graph(m.V, m.F);
  for (const DualEdge& e : g.edges) {
    EXPECT_TRUE(std::isfinite(e.angle));
    EXPECT_TRUE(std::isfinite(e.length));
  }
  ASSERT_EQ(g.edges.size(), 2u);
  EXPECT_EQ(g.edges[0].angle, 0.0);  // next to the degenerate face
  int count = 0;
  dual_components(g, &count);
  EXPECT_EQ(count, 1);
  // A single face has no dual edges; an empty mesh gives an empty graph.
  Mesh one = folded_pair(0.0);
  one.F.conservativeResize(1, 3);
  EXPECT_TRUE(dual_graph(one.V, one.F).edges.empty());
  EXPECT_EQ(dual_graph(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3)).num_faces, 0);
}

TEST(DualGraph, RejectsOutOfRangeIndices) {
  Mesh m = folded_pair(0.0);
  m.F(1, 2) = 9;
  EXPECT_THROW(dual_graph(m.V, m.F), PreconditionError);
}

}  // namespace
}  // namespace partsynth
