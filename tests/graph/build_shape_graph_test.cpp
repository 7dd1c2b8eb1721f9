#include "partsynth/graph/build_shape_graph.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_meshes.h"

using namespace partsynth;
using partsynth::testing::append_part;
using partsynth::testing::box_mesh;

namespace {

/// A seat (label 1) on four legs (label 0) at the corners, legs penetrating the seat by 0.01.
Shape four_legged(double spread = 0.4, double leg_half_height = 0.2) {
  Shape s;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? spread : -spread, z = (i & 2) ? spread : -spread;
    append_part(s, box_mesh({x, leg_half_height, z}, {0.04, leg_half_height, 0.04}), 0);
  }
  append_part(s, box_mesh({0, 2 * leg_half_height + 0.04, 0}, {0.5, 0.05, 0.5}), 1);
  return s;
}

}  // namespace

TEST(ShapeGraph, SharedEdgeContactIsTheBoundaryVertices) {
  // One closed box; its two +y faces carry label 1, the other ten label 0.
  Shape s;
  append_part(s, box_mesh(Eigen::Vector3d::Zero(), {0.3, 0.2, 0.1}), 0);
  s.labels[6] = s.labels[7] = 1;
  ShapeGraph g = build_shape_graph(s);
  ASSERT_EQ(g.parts.size(), 2u);
  ASSERT_EQ(g.adjacency.size(), 1u);
  const AdjacencyEdge& e = g.adjacency[0];
  EXPECT_EQ(e.kind, AdjacencyKind::shared_edges);
  EXPECT_EQ(g.parts[e.p].label, 0);
  EXPECT_EQ(e.contact.num_points, 4);  // the four corners of the top face
  EXPECT_NEAR((e.contact.center - Eigen::Vector3d(0, 0.2, 0)).norm(), 0.0, 1e-12);
  // p (the ten faces, box center 0) lies below q (the top): the normal points from q to p.
  EXPECT_NEAR(e.contact.normal().dot(-Eigen::Vector3d::UnitY()), 1.0, 1e-12);
  EXPECT_NEAR(e.contact.diameter, std::hypot(0.6, 0.2), 1e-12);
  EXPECT_FALSE(e.contact.degenerate);
  EXPECT_TRUE(g.connected());
}

TEST(ShapeGraph, FourLegsAreAdjacentToTheSeatAndMutuallySymmetric) {
  ShapeGraph g = build_shape_graph(four_legged());
  ASSERT_EQ(g.parts.size(), 5u);
  EXPECT_EQ(g.adjacency.size(), 4u);
  for (const AdjacencyEdge& e : g.adjacency) {
    EXPECT_EQ(g.parts[e.p].label, 0);
    EXPECT_EQ(g.parts[e.q].label, 1);
    EXPECT_EQ(e.kind, AdjacencyKind::intersection);
    EXPECT_NEAR(e.contact.center.y(), 0.4 + 0.04 - 0.05, 1e-9);  // seat's bottom plane
  }
  EXPECT_TRUE(g.connected());
  EXPECT_EQ(g.symmetric_group(0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(g.symmetric_group(4), (std::vector<int>{4}));
  EXPECT_EQ(g.label_adjacency(), (std::vector<std::pair<int, int>>{{0, 1}}));
  EXPECT_EQ(g.labels_present(), (std::vector<int>{0, 1}));
}

TEST(ShapeGraph, PartsOfDifferentSizeAreNotSymmetric) {
  Shape s;
  append_part(s, box_mesh({-0.4, 0.2, 0}, {0.04, 0.2, 0.04}), 0);
  append_part(s, box_mesh({0.4, 0.2, 0}, {0.1, 0.2, 0.1}), 0);
  append_part(s, box_mesh({0, 0.44, 0}, {0.5, 0.05, 0.5}), 1);
  ShapeGraph g = build_shape_graph(s);
  EXPECT_TRUE(g.symmetry.empty());
  EXPECT_EQ(g.adjacency.size(), 2u);
}

TEST(ShapeGraph, RotationalSymmetryOfThreeTiltedHandles) {
  // Three boxes around the y axis at 120°, each turned by an extra 0.3 rad about its own vertical
  // axis, so no mirror plane between two of them maps one onto the other; a rotation does.
  Shape s;
  append_part(s, box_mesh({0, 0.5, 0}, {0.2, 0.5, 0.2}), 1);
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    Eigen::Matrix3d R = Eigen::AngleAxisd(a + 0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d c =
        Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0.3, 0.5, 0);
    append_part(s, box_mesh(c, {0.15, 0.1, 0.03}, R), 0);
  }
  ShapeGraph g = build_shape_graph(s);
  ASSERT_EQ(g.parts.size(), 4u);
  ASSERT_EQ(g.symmetry.size(), 3u);
  for (const SymmetryEdge& e : g.symmetry) EXPECT_EQ(e.kind, SymmetryKind::rotational);
}

TEST(ShapeGraph, NearlyTouchingPartsAreAdjacentWithinTheGapOnly) {
  for (double gap : {0.005, 0.2}) {
    Shape s;
    append_part(s, box_mesh({0, 0.25, 0}, {0.1, 0.25, 0.1}), 0);
    append_part(s, box_mesh({0, 0.5 + gap + 0.05, 0}, {0.5, 0.05, 0.5}), 1);
    ShapeGraph g = build_shape_graph(s);  // default gap: 1% of the ~1.6 diagonal
    if (gap < 0.01) {
      ASSERT_EQ(g.adjacency.size(), 1u) << gap;
      EXPECT_EQ(g.adjacency[0].kind, AdjacencyKind::near_gap);
      EXPECT_NEAR(g.adjacency[0].contact.center.y(), 0.5 + gap / 2, 1e-9);
      EXPECT_NEAR(std::abs(g.adjacency[0].contact.normal().y()), 1.0, 1e-9);
    } else {
      EXPECT_TRUE(g.adjacency.empty()) << gap;
      EXPECT_FALSE(g.connected());
      EXPECT_FALSE(g.notes.empty());
    }
  }
}

TEST(ShapeGraph, IntersectingSameLabelPartsAreMerged) {
  Shape s;
  append_part(s, box_mesh({0, 0, 0}, {0.3, 0.1, 0.1}), 0);
  append_part(s, box_mesh({0.25, 0.05, 0}, {0.1, 0.1, 0.1}), 0);  // interpenetrates the first
  append_part(s, box_mesh({3, 0, 0}, {0.1, 0.1, 0.1}), 0);        // far away
  ShapeGraph g = build_shape_graph(s);
  ASSERT_EQ(g.parts.size(), 2u);
  EXPECT_EQ(g.parts[0].faces.size(), 24u);
  // Each OBB contains its faces' vertices.
  for (const PartNode& p : g.parts)
    for (int f : p.faces)
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(p.obb.contains(s.mesh.V.row(s.mesh.F(f, k)), 1e-9));
  GraphOptions keep;
  keep.merge_intersecting_parts = false;
  EXPECT_EQ(build_shape_graph(s, keep).parts.size(), 3u);
}

TEST(ShapeGraph, DegenerateInputsGiveNotesNotCrashes) {
  // One label only.
  Shape one;
  append_part(one, box_mesh({0, 0, 0}, {0.1, 0.2, 0.3}), 0);
  ShapeGraph g1 = build_shape_graph(one);
  EXPECT_TRUE(g1.adjacency.empty());
  EXPECT_FALSE(g1.notes.empty());
  // A part of one face, touching a box at a single vertex (a degenerate contact).
  Shape tri;
  append_part(tri, box_mesh({0, 0, 0}, {0.5, 0.5, 0.5}), 1);
  Mesh t;
  t.V.resize(3, 3);
  t.V << 0.5, 0.5, 0.5, 1.5, 0.9, 0.5, 1.2, 1.5, 0.9;
  t.F.resize(1, 3);
  t.F << 0, 1, 2;
  append_part(tri, t, 0);
  ShapeGraph g2 = build_shape_graph(tri);
  ASSERT_EQ(g2.parts.size(), 2u);
  ASSERT_EQ(g2.adjacency.size(), 1u);
  EXPECT_TRUE(g2.adjacency[0].contact.degenerate);
  EXPECT_TRUE(g2.adjacency[0].contact.vectors.allFinite());
  EXPECT_NEAR(g2.adjacency[0].contact.vectors.determinant(), 1.0, 1e-9);
  // An empty shape.
  Shape empty;
  ShapeGraph g3 = build_shape_graph(empty);
  EXPECT_TRUE(g3.parts.empty());
  EXPECT_FALSE(g3.connected());
}
