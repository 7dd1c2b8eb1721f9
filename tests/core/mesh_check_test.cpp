#include "partsynth/core/mesh_check.h"

#include <gtest/gtest.h>

using namespace partsynth;

namespace {
Mesh two_triangles() {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 3, 2;
  return m;
}
}  // namespace

TEST(MeshCheck, CleanMeshHasNoIssues) {
  MeshCheck c = check_mesh(two_triangles());
  EXPECT_TRUE(c.clean());
  EXPECT_EQ(c.usable.sum(), 2);
}

TEST(MeshCheck, FindsRepeatedIndexAndCollinearFaces) {
  Mesh m = two_triangles();
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 2, 0, 0;  // collinear with vertices 0 and 1
  m.F.conservativeResize(4, 3);
  m.F.row(2) << 0, 0, 1;
  m.F.row(3) << 0, 1, 4;
  MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.degenerate_faces, (std::vector<int>{2, 3}));
  EXPECT_TRUE(c.duplicate_faces.empty());
  EXPECT_EQ(c.usable.sum(), 2);
  EXPECT_EQ(c.usable[2], 0);
}

TEST(MeshCheck, FindsDuplicateFaceInAnyOrderOrOrientation) {
  Mesh m = two_triangles();
  m.F.conservativeResize(4, 3);
  m.F.row(2) << 2, 1, 0;  // reversed copy of face 0
  m.F.row(3) << 3, 2, 1;  // rotated copy of face 1
  MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.duplicate_faces, (std::vector<int>{2, 3}));
  EXPECT_EQ(c.usable.head(2).sum(), 2);
}
