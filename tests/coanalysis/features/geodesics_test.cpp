// Dijkstra on the vertex graph, the bridged graph, and the sampled AGD (thesis §3.1.1, Hilaga
// 2001).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/agd.h"
#include "partsynth/coanalysis/features/geodesic_graph.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

TEST(MeshGeodesics, GridDistancesAreEdgePathLengths) {
  const Mesh g = grid(4);  // 5×5 vertices, spacing 0.25, diagonals from (i,j+1) to (i+1,j)
  const VertexGraph graph = mesh_edge_graph(g.V, g.F);
  EXPECT_EQ(graph.num_vertices(), 25);
  EXPECT_EQ(graph.targets.size(), 2u * (2 * 4 * 5 + 16));  // 40 axis edges + 16 diagonals
  const Eigen::VectorXd d = dijkstra_distances(graph, {0});
  EXPECT_DOUBLE_EQ(d[0], 0);
  EXPECT_DOUBLE_EQ(d[4], 1.0);   // along x
  EXPECT_DOUBLE_EQ(d[20], 1.0);  // along z
  // Opposite corner (1,1): the diagonals run the other way, so the path is the L (length 2).
  EXPECT_NEAR(d[24], 2.0, 1e-12);
  // Anti-diagonal corner (0,1) ↔ (1,0) runs along 4 diagonals.
  EXPECT_NEAR(dijkstra_distances(graph, {20})[4], 4 * 0.25 * std::sqrt(2.0), 1e-12);
}

TEST(MeshGeodesics, UnreachableIsInfinite) {
  const Mesh m = concat(tetrahedron(), box_mesh(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::Ones()));
  const VertexGraph graph = mesh_edge_graph(m.V, m.F);
  int n = 0;
  graph_components(graph, &n);
  EXPECT_EQ(n, 2);
  EXPECT_TRUE(std::isinf(dijkstra_distances(graph, {0})[4]));
}

TEST(GeodesicGraph, BridgesComponentsByTheirClosestVertices) {
  // Two unit cubes, the second 3 apart along x: the gap between their nearest corners is 1.
  const Mesh m = concat(box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5)),
                        box_mesh(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d::Constant(0.5)));
  const VertexGraph graph = connected_vertex_graph(m);
  int n = 0;
  graph_components(graph, &n);
  EXPECT_EQ(n, 1);
  // From corner 0 (-0.5,-0.5,-0.5) of the first cube to corner 0 of the second (1.5, …): along
  // the first cube's x edge (1), the bridge (1), nothing more.
  EXPECT_NEAR(dijkstra_distances(graph, {0})[8], 2.0, 1e-12);
}

TEST(GeodesicGraph, WeldsCoincidentVertices) {
  // A grid split into two halves with duplicated seam vertices behaves like the welded grid.
  Mesh g = grid(4);
  Mesh split;
  split.V = g.V;
  split.F = g.F;
  const int nv = static_cast<int>(g.V.rows());
  split.V.conservativeResize(2 * nv, 3);
  split.V.bottomRows(nv) = g.V;
  for (int f = 0; f < split.F.rows(); ++f)
    if (f >= split.F.rows() / 2) split.F.row(f).array() += nv;  // upper half uses the copies
  const Eigen::VectorXd welded = dijkstra_distances(mesh_edge_graph(g.V, g.F), {0});
  const Eigen::VectorXd bridged = dijkstra_distances(connected_vertex_graph(split), {0});
  EXPECT_NEAR(bridged[nv + 24], welded[24], 1e-12);
}

TEST(Agd, SampledEstimateMatchesAllPairsOnASphereAndACylinder) {
  for (const Mesh& m : {icosphere(3), cylinder(0.3, 2.0, 32, 24)}) {
    const VertexGraph graph = connected_vertex_graph(m);
    const Eigen::VectorXd exact = vertex_agd(all_geodesics(m, graph));
    const Eigen::VectorXd approx = vertex_agd(sample_geodesics(m, graph, 64));
    const double rel = (approx - exact).cwiseAbs().maxCoeff() / exact.maxCoeff();
    EXPECT_LT(rel, 0.03) << m.V.rows() << " vertices";
  }
}

TEST(Agd, GraphDistancesOnASphereAreCloseToGreatCircles) {
  // On the unit sphere the AGD from any point is ∫ θ dA / 4π = π/2; Dijkstra on the mesh edges
  // overestimates geodesics by a few percent (and the inscribed mesh is slightly smaller).
  const Mesh m = icosphere(3);
  const Eigen::VectorXd agd = vertex_agd(all_geodesics(m, connected_vertex_graph(m)));
  EXPECT_NEAR(agd.mean(), std::numbers::pi / 2, 0.08 * std::numbers::pi / 2);
  // Symmetric shape: nearly constant.
  EXPECT_LT((agd.maxCoeff() - agd.minCoeff()) / agd.mean(), 0.03);
}

TEST(Agd, NormalizedFeatureIsAtMostOneAndLargestAtTheEnds) {
  const Mesh m = cylinder(0.2, 3.0, 16, 30);
  const Eigen::VectorXd f = agd_feature(m, sample_geodesics(m, connected_vertex_graph(m), 64));
  EXPECT_NEAR(f.maxCoeff(), 1.0, 1e-12);
  // Faces at mid height have a smaller AGD than the caps.
  double mid = 0, cap = 0;
  int nm = 0, nc = 0;
  for (int i = 0; i < m.F.rows(); ++i) {
    const double y = (m.V(m.F(i, 0), 1) + m.V(m.F(i, 1), 1) + m.V(m.F(i, 2), 1)) / 3;
    if (std::abs(y - 1.5) < 0.2) mid += f[i], ++nm;
    if (y < 0.05 || y > 2.95) cap += f[i], ++nc;
  }
  EXPECT_LT(mid / nm, 0.8 * cap / nc);
}

}  // namespace
}  // namespace partsynth
