#include "partsynth/graph/spatial_features.h"

#include <cmath>

#include <gtest/gtest.h>

#include "partsynth/geometry/obb.h"
#include "partsynth/graph/build_shape_graph.h"
#include "test_meshes.h"

using namespace partsynth;
using partsynth::testing::append_part;
using partsynth::testing::box_mesh;
using partsynth::testing::rotation_z;

TEST(BoundedRelativeScale, Equations44And45AndTheirInverse) {
  EXPECT_DOUBLE_EQ(bounded_relative_scale(1.0, 2.0, true), -0.5);   // s_o = 0.5 -> 0.5 - 1
  EXPECT_DOUBLE_EQ(bounded_relative_scale(2.0, 1.0, true), 0.5);    // s_o = 2 -> 1 - 1/2
  EXPECT_DOUBLE_EQ(bounded_relative_scale(2.0, 1.0, false), -0.5);  // ordered by label: q first
  EXPECT_DOUBLE_EQ(bounded_relative_scale(3.0, 3.0, true), 0.0);
  for (double s : {-0.8, -0.25, 0.0, 0.3, 0.9})
    for (bool first : {true, false}) {
      const double sr = relative_scale_from_bounded(s, first);  // eq. 4.9
      EXPECT_NEAR(bounded_relative_scale(sr, 1.0, first), s, 1e-15);
    }
}

TEST(SpatialFeatures, TiltedBoxOnSeatGivesKnownFeatures) {
  // q: a seat, axis-aligned 1.0 x 0.1 x 0.8 (half 0.5, 0.05, 0.4), centered at the origin.
  // p: a leg-like box 0.1 x 0.5 x 0.16 rotated by alpha about z, standing on the seat so that it
  // penetrates the seat's top face slightly, at a horizontal offset (0.2, -, 0.1).
  const double alpha = 0.2;
  const Eigen::Vector3d half_q(0.5, 0.05, 0.4), half_p(0.05, 0.25, 0.08);
  const Eigen::Matrix3d R = rotation_z(alpha);
  const Eigen::Vector3d c_p(0.2, 0.05 + 0.25 * std::cos(alpha) - 0.01, 0.1);
  Shape shape;
  append_part(shape, box_mesh(c_p, half_p, R), 0);                   // label 0: p
  append_part(shape, box_mesh(Eigen::Vector3d::Zero(), half_q), 1);  // label 1: q
  ShapeGraph g = build_shape_graph(shape);
  ASSERT_EQ(g.parts.size(), 2u);
  ASSERT_EQ(g.adjacency.size(), 1u);
  const AdjacencyEdge& e = g.adjacency[0];
  EXPECT_EQ(e.kind, AdjacencyKind::intersection);
  EXPECT_EQ(g.parts[e.p].label, 0);
  // The contact lies in the seat's top plane: its normal is +y (from q toward p).
  EXPECT_NEAR(e.contact.normal().dot(Eigen::Vector3d::UnitY()), 1.0, 1e-9);
  EXPECT_NEAR(e.contact.center.y(), 0.05, 1e-9);

  const Eigen::Vector4d x =
      spatial_features(g.parts[e.p].obb, g.parts[e.q].obb, e.contact.normal());
  // Merged box: in the seat's (axis-aligned) frame, the extent over both boxes' corners.
  Eigen::Vector3d lo = -half_q, hi = half_q;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d l((k & 1) ? half_p.x() : -half_p.x(), (k & 2) ? half_p.y() : -half_p.y(),
                      (k & 4) ? half_p.z() : -half_p.z());
    const Eigen::Vector3d c = c_p + R * l;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const double D = (hi - lo).norm();
  EXPECT_NEAR(x[k_vertical], c_p.y() / D, 1e-9);
  EXPECT_NEAR(x[k_horizontal], std::hypot(0.2, 0.1) / D, 1e-9);
  EXPECT_NEAR(x[k_angle], alpha, 1e-9);  // the leg's long axis is tilted by alpha from the normal
  EXPECT_NEAR(x[k_scale], 2 * half_p.norm() / (2 * half_q.norm()) - 1.0, 1e-9);
}

TEST(SpatialFeatures, NearIsotropicAxesUseTheNormalsProjection) {
  // A square frame (two equal extents): PCA may pick any axes in that plane; the direction best
  // aligned with a normal inside that plane must then be the normal itself (θ = 0), not a
  // diagonal artefact (THESIS-NOTES 7).
  Obb square;
  square.axes = rotation_z(0.7);  // "diagonal" axes in the x–y plane
  square.half_extents = Eigen::Vector3d(0.5, 0.5, 0.02);
  square.variances = Eigen::Vector3d(0.1, 0.098, 0.0001);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitY();
  Obb seat;
  seat.half_extents = Eigen::Vector3d(0.5, 0.4, 0.05);
  seat.variances = Eigen::Vector3d(0.08, 0.05, 0.001);
  seat.axes.col(0) = Eigen::Vector3d::UnitX();
  seat.axes.col(1) = Eigen::Vector3d::UnitZ();
  seat.axes.col(2) = -Eigen::Vector3d::UnitY();
  const Eigen::Vector4d x = spatial_features(square, seat, n);
  EXPECT_NEAR(x[k_angle], 0.0, 1e-12);
  SpatialFeatureOptions no_ties;
  no_ties.isotropy_tolerance = 0.0;
  EXPECT_NEAR(spatial_features(square, seat, n, no_ties)[k_angle], 0.7, 1e-9);
}
