#include "partsynth/geometry/mesh_measures.h"

#include <cmath>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

using namespace partsynth;

namespace {
// Two disjoint triangles (faces 0, 1) and a 2-quad strip of 4 triangles (faces 2–5):
//   9 -- 10 -- 11
//   |  / |   / |      faces (6,7,10), (6,10,9), (7,8,11), (7,11,10)
//   6 -- 7 --- 8
struct TestMesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};
TestMesh strip_mesh() {
  TestMesh m;
  m.V.resize(12, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0,  // triangle 0
      5, 0, 0, 5, 2, 0, 5, 0, 2,     // triangle 1 (in the plane x = 5)
      0, 0, 1, 1, 0, 1, 2, 0, 1,     // strip bottom row (y = 0, z = 1)
      0, 1, 1, 1, 1, 1, 2, 1, 1;     // strip top row
  m.F.resize(6, 3);
  m.F << 0, 1, 2, 3, 4, 5, 6, 7, 10, 6, 10, 9, 7, 8, 11, 7, 11, 10;
  return m;
}
}  // namespace

TEST(MeshMeasures, AreasNormalsCentroidsDiagonal) {
  const TestMesh m = strip_mesh();
  const Eigen::VectorXd A = face_areas(m.V, m.F);
  ASSERT_EQ(A.size(), 6);
  EXPECT_NEAR(A[0], 0.5, 1e-15);
  EXPECT_NEAR(A[1], 2.0, 1e-15);
  for (int f = 2; f < 6; ++f) EXPECT_NEAR(A[f], 0.5, 1e-15);
  const Eigen::MatrixXd N = face_normals(m.V, m.F);
  EXPECT_NEAR((N.row(0) - Eigen::RowVector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((N.row(1) - Eigen::RowVector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  for (int f = 2; f < 6; ++f)
    EXPECT_NEAR((N.row(f) - Eigen::RowVector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  const Eigen::MatrixXd C = face_centroids(m.V, m.F);
  EXPECT_NEAR((C.row(1) - Eigen::RowVector3d(5, 2.0 / 3, 2.0 / 3)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(bounding_box_diagonal(m.V), std::sqrt(25.0 + 4.0 + 4.0), 1e-15);
  EXPECT_EQ(bounding_box_diagonal(Eigen::MatrixXd(0, 3)), 0.0);
}

TEST(MeshMeasures, ZeroAreaFaceHasZeroNormal) {
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  EXPECT_EQ(face_areas(V, F)[0], 0.0);
  EXPECT_EQ(face_normals(V, F).row(0).norm(), 0.0);
}

TEST(MeshMeasures, ComponentsOverSharedVertices) {
  const TestMesh m = strip_mesh();
  const FaceComponents c = face_components(m.F);
  EXPECT_EQ(c.count, 3);
  EXPECT_EQ(c.component, (Eigen::VectorXi(6) << 0, 1, 2, 2, 2, 2).finished());
  // Two triangles sharing only a vertex are one component.
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 2, 3, 4;
  EXPECT_EQ(face_components(F).count, 1);
}

TEST(MeshMeasures, AdjacencyAcrossEdges) {
  const TestMesh m = strip_mesh();
  const Eigen::MatrixXi A = face_adjacency(m.F);
  Eigen::MatrixXi want(6, 3);
  want << -1, -1, -1,  //
      -1, -1, -1,      //
      -1, 5, 3,        // (6,7) boundary, (7,10) -> face 5, (10,6) -> face 3
      2, -1, -1,       // (6,10) -> face 2
      -1, -1, 5,       // (11,7) -> face 5
      4, -1, 2;        // (7,11) -> face 4, (10,7) -> face 2
  EXPECT_EQ(A, want);
}

TEST(MeshMeasures, NonManifoldEdgeChainsItsFacesInACycle) {
  // Three fins on edge (0,1), one with opposite winding; a degenerate face (5,5,6).
  Eigen::MatrixXi F(4, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 5, 5, 6;
  const Eigen::MatrixXi A = face_adjacency(F);
  EXPECT_EQ(A(0, 0), 1);
  EXPECT_EQ(A(1, 0), 2);
  EXPECT_EQ(A(2, 0), 0);
  EXPECT_EQ(A.row(3), Eigen::RowVector3i(-1, -1, -1));
  EXPECT_EQ(A.col(1), Eigen::Vector4i(-1, -1, -1, -1));
}

TEST(MeshMeasures, RejectsBadIndices) {
  const TestMesh m = strip_mesh();
  Eigen::MatrixXi F = m.F;
  F(2, 1) = 12;
  EXPECT_THROW(face_areas(m.V, F), PreconditionError);
  F(2, 1) = -1;
  EXPECT_THROW(face_components(F), PreconditionError);
  EXPECT_THROW(face_adjacency(Eigen::MatrixXi::Zero(2, 4)), PreconditionError);
  EXPECT_THROW(face_centroids(Eigen::MatrixXd::Zero(3, 2), m.F), PreconditionError);
}
