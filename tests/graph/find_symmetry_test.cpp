// Symmetry edges (thesis §4.3.1): modelled legs that are meant to be symmetric but are not
// exactly equal form one group; transforms that turn up sideways, and a part that merely fits
// inside a larger one, do not count.
#include "partsynth/graph/find_symmetry.h"

#include <gtest/gtest.h>

#include "partsynth/graph/build_shape_graph.h"
#include "real_data.h"
#include "test_meshes.h"

namespace partsynth {
namespace {

using testing::append_part;
using testing::box_mesh;

/// A seat (label 1) on four legs (label 0) at the corners of a 0.8 × 0.7 rectangle; leg k is
/// `thick[k]` half-thick and `half_height[k]` half-high, standing on y = 0, and reaches 0.01
/// into the seat.
Shape chair_with_legs(const double (&thick)[4], const double (&half_height)[4]) {
  Shape s;
  for (int k = 0; k < 4; ++k) {
    const double x = (k & 1) ? 0.4 : -0.4, z = (k & 2) ? 0.35 : -0.35;
    append_part(s, box_mesh({x, half_height[k], z}, {thick[k], half_height[k], thick[k]}), 0);
  }
  append_part(s, box_mesh({0, 0.44, 0}, {0.5, 0.05, 0.45}), 1);
  return s;
}

/// Parts of label 0, one per mesh.
Shape parts_of_label_0(const std::vector<Mesh>& meshes) {
  Shape s;
  for (const Mesh& m : meshes) append_part(s, m, 0);
  return s;
}

TEST(FindSymmetry, FourSlightlyUnequalLegsFormOneGroup) {
  // Thickness 0.030–0.042 (40 % apart, as modelled legs are) and one back leg 7.5 % longer,
  // reaching further into the seat: every sorted extent within 25 % of the leg's size, and each
  // leg maps onto the others within 2 % of the shape diagonal.
  const Shape s = chair_with_legs({0.030, 0.036, 0.042, 0.033}, {0.2, 0.2, 0.2, 0.215});
  const ShapeGraph g = build_shape_graph(s);
  ASSERT_EQ(g.parts.size(), 5u);
  EXPECT_EQ(g.symmetric_group(0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(g.symmetric_group(4), (std::vector<int>{4}));
  for (const SymmetryEdge& e : g.symmetry) {
    EXPECT_LE(e.error, 0.02);
  }
  // Each leg is symmetric to at least two others directly (not only through a chain).
  std::vector<int> degree(4, 0);
  for (const SymmetryEdge& e : g.symmetry)
    ++degree[static_cast<size_t>(e.a)], ++degree[static_cast<size_t>(e.b)];
  for (int k = 0; k < 4; ++k) EXPECT_GE(degree[static_cast<size_t>(k)], 2) << "leg " << k;
}

TEST(FindSymmetry, ExtentsAreComparedRelativeToThePartsSize) {
  // Two legs 0.03 and 0.04 thick (33 % apart per axis) and 0.4 long: 2.5 % apart relative to
  // their size, and images of each other within the geometric tolerance.
  EXPECT_EQ(build_shape_graph(parts_of_label_0({box_mesh({-0.4, 0.2, 0}, {0.03, 0.2, 0.03}),
                                                box_mesh({0.4, 0.2, 0}, {0.04, 0.2, 0.04})}))
                .symmetry.size(),
            1u);
  // A much thicker part (0.08 apart against 0.2 of size) is not "similar in length".
  EXPECT_TRUE(build_shape_graph(parts_of_label_0({box_mesh({-0.4, 0.2, 0}, {0.03, 0.2, 0.03}),
                                                  box_mesh({0.4, 0.2, 0}, {0.11, 0.2, 0.11})}))
                  .symmetry.empty());
}

TEST(FindSymmetry, APartInsideALargerOneIsNotItsImage) {
  // A short post (y 0.15–0.45) and a tall one (y 0–0.6) on the same center height, the tall one
  // of three overlapping boxes (one part, with vertices at y = 0, 0.14, 0.16, 0.44, 0.46, 0.6):
  // mirrored onto the tall post, every vertex of the short one lies within 0.01 of a vertex of
  // it, but a third of the tall post's vertices lie 0.15 from the short one.
  GraphOptions o;
  o.symmetry_extent_tolerance = 1.0;  // let the geometric test decide
  const Shape s = parts_of_label_0(
      {box_mesh({-0.3, 0.30, 0}, {0.04, 0.15, 0.04}), box_mesh({0.3, 0.08, 0}, {0.04, 0.08, 0.04}),
       box_mesh({0.3, 0.30, 0}, {0.04, 0.16, 0.04}), box_mesh({0.3, 0.52, 0}, {0.04, 0.08, 0.04})});
  const ShapeGraph g = build_shape_graph(s, o);
  ASSERT_EQ(g.parts.size(), 2u);  // the three boxes of the tall post are merged
  EXPECT_TRUE(g.symmetry.empty());
}

TEST(FindSymmetry, MirrorsAndRotationsKeepUp) {
  // A horizontal plate beside a vertical plate of the same size (an airplane's stabilizer and
  // fin): a mirror across a 45° plane maps one onto the other, but it turns up sideways.
  const Shape s = parts_of_label_0({box_mesh({0.3, 0.0, 0}, {0.2, 0.01, 0.1}),    // horizontal
                                    box_mesh({0.0, 0.3, 0}, {0.01, 0.2, 0.1})});  // vertical
  GraphOptions o;
  EXPECT_TRUE(build_shape_graph(s, o).symmetry.empty());
  // With z up the mirror plane (normal (−1, 1, 0)/√2) contains up: the plates are mirror images.
  o.up = Eigen::Vector3d::UnitZ();
  const ShapeGraph gz = build_shape_graph(s, o);
  ASSERT_EQ(gz.symmetry.size(), 1u);
  EXPECT_EQ(gz.symmetry[0].kind, SymmetryKind::reflective);
}

TEST(FindSymmetry, EveryFourLeggedCosegChairHasOneGroupOfLegs) {
  PARTSYNTH_REQUIRE_DATASET(testing::coseg_chairs_dir());
  const Collection c = testing::coseg_chairs();
  const int legs = *c.labels.find("legs");
  int four_legged = 0;
  for (const Shape& shape : c.shapes) {
    const ShapeGraph g = build_shape_graph(shape);
    std::vector<int> leg_parts;
    for (int p = 0; p < static_cast<int>(g.parts.size()); ++p)
      if (g.parts[static_cast<size_t>(p)].label == legs) leg_parts.push_back(p);
    if (leg_parts.size() != 4) continue;
    ++four_legged;
    EXPECT_EQ(g.symmetric_group(leg_parts[0]), leg_parts) << "shape " << shape.name;
  }
  EXPECT_EQ(four_legged, 16);  // the dataset's four-legged chairs
}

}  // namespace
}  // namespace partsynth
