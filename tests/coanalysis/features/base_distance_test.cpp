// The base-distance feature (coanalysis/features/base_distance.cpp): graph distance from the
// lowest vertices along up, per face the mean of its corners over the largest face value.
#include "partsynth/coanalysis/features/base_distance.h"

#include <gtest/gtest.h>

#include "partsynth/coanalysis/features/geodesic_graph.h"
#include "test_meshes.h"

using namespace partsynth;

namespace {

/// A box from y = 0 to y = 2 with a 1 × 0.5 footprint: every vertex's distance from the
/// bottom is its height (the vertical edges, length 2, are shorter than the side diagonals).
Mesh tall_box() { return partsynth::testing::box_mesh({0, 1, 0}, {0.5, 1, 0.25}); }

/// Per face the mean of `height(vertex)` over its corners, divided by the largest.
Eigen::VectorXd expected_from(const Mesh& m, double (*height)(double)) {
  Eigen::VectorXd e(m.num_faces());
  for (int i = 0; i < m.num_faces(); ++i)
    e[i] = (height(m.V(m.F(i, 0), 1)) + height(m.V(m.F(i, 1), 1)) + height(m.V(m.F(i, 2), 1))) / 3;
  return e / e.maxCoeff();
}

}  // namespace

TEST(BaseDistance, DistanceFromTheLowestVertices) {
  const Mesh m = tall_box();
  const Eigen::VectorXd f = base_distance_feature(m, connected_vertex_graph(m), {0, 1, 0});
  EXPECT_TRUE(f.isApprox(expected_from(m, [](double y) { return y; }), 1e-12)) << f.transpose();
  EXPECT_EQ(f[4], 0.0);  // the bottom faces touch only base vertices
  EXPECT_EQ(f[5], 0.0);
  EXPECT_NEAR(f[6], 1.0, 1e-12);        // the top faces are the farthest
  EXPECT_NEAR(f[0], 1.0 / 3.0, 1e-12);  // two bottom corners, one top corner
  EXPECT_NEAR(f[1], 2.0 / 3.0, 1e-12);
}

TEST(BaseDistance, UpsideDownMeasuresFromTheTop) {
  const Mesh m = tall_box();
  const Eigen::VectorXd f = base_distance_feature(m, connected_vertex_graph(m), {0, -2, 0});
  EXPECT_TRUE(f.isApprox(expected_from(m, [](double y) { return 2 - y; }), 1e-12)) << f.transpose();
  EXPECT_EQ(f[6], 0.0);
  EXPECT_NEAR(f[4], 1.0, 1e-12);
}

TEST(BaseDistance, ScaleInvariantAndZeroWithoutUp) {
  const Mesh m = tall_box();
  Mesh big = m;
  big.V *= 7.5;
  const Eigen::VectorXd a = base_distance_feature(m, connected_vertex_graph(m), {0, 1, 0});
  const Eigen::VectorXd b = base_distance_feature(big, connected_vertex_graph(big), {0, 1, 0});
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  EXPECT_EQ(base_distance_feature(m, connected_vertex_graph(m), Eigen::Vector3d::Zero()),
            Eigen::VectorXd::Zero(12));
}
