#include "partsynth/geometry/sub_mesh.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

using namespace partsynth;

namespace {
/// Two triangles sharing the edge 1–2, and a third one apart (vertices 4, 5, 6).
Mesh three_faces() {
  Mesh m;
  m.V.resize(7, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 3, 2, 4, 5, 6;
  return m;
}
}  // namespace

TEST(SubMesh, KeepsTheFacesInOrderWithTheirVerticesInOrderOfFirstUse) {
  const Mesh m = three_faces();
  const Mesh s = sub_mesh(m, {1, 2});
  ASSERT_EQ(s.num_faces(), 2);
  ASSERT_EQ(s.num_vertices(), 6);
  // Face 1 (1, 3, 2) becomes (0, 1, 2); face 2 (4, 5, 6) becomes (3, 4, 5).
  EXPECT_EQ(s.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(s.F.row(1), Eigen::RowVector3i(3, 4, 5));
  EXPECT_EQ(s.V.row(0), m.V.row(1));
  EXPECT_EQ(s.V.row(1), m.V.row(3));
  EXPECT_EQ(s.V.row(2), m.V.row(2));
  EXPECT_EQ(s.V.row(5), m.V.row(6));
  // Every face's corners are where they were.
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.V.row(s.F(i, k)), m.V.row(m.F(i + 1, k)));
}

TEST(SubMesh, SharedVerticesStayShared) {
  const Mesh s = sub_mesh(three_faces(), {0, 1});
  EXPECT_EQ(s.num_vertices(), 4);  // 0, 1, 2, 3: the edge 1–2 is still one edge
  EXPECT_EQ(s.F(1, 0), s.F(0, 1));
  EXPECT_EQ(s.F(1, 2), s.F(0, 2));
}

TEST(SubMesh, NoFacesAndBadFaces) {
  const Mesh empty = sub_mesh(three_faces(), {});
  EXPECT_EQ(empty.num_faces(), 0);
  EXPECT_EQ(empty.num_vertices(), 0);
  EXPECT_THROW(sub_mesh(three_faces(), {3}), PreconditionError);
  EXPECT_THROW(sub_mesh(three_faces(), {-1}), PreconditionError);
}
