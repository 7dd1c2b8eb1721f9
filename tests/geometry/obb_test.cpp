#include "partsynth/geometry/obb.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "geometry_test_meshes.h"
#include "partsynth/core/error.h"

using namespace partsynth;
using partsynth::testing::box_corners;
using partsynth::testing::generic_rotation;

TEST(Obb, RotatedBoxCornersRecoverTheBox) {
  const Eigen::Matrix3d R = generic_rotation();
  const Eigen::Vector3d c(1, 2, 3), h(3, 2, 1);
  const Eigen::MatrixXd P = box_corners(c, R, h);
  const Obb box = obb_from_points(P);
  EXPECT_NEAR((box.center - c).norm(), 0.0, 1e-9);
  EXPECT_NEAR((box.half_extents - h).norm(), 0.0, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(box.axes.col(k).dot(R.col(k))), 1.0, 1e-12);
  EXPECT_NEAR((box.variances - Eigen::Vector3d(9, 4, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(box.diameter(), 2.0 * std::sqrt(14.0), 1e-9);
  EXPECT_NEAR(box.volume(), 48.0, 1e-9);
  for (int r = 0; r < 8; ++r) EXPECT_TRUE(box.contains(P.row(r).transpose(), 1e-9));
  EXPECT_FALSE(box.contains(c + 3.1 * R.col(0), 1e-9));
  EXPECT_TRUE(box.contains(c + 3.1 * R.col(0), 0.2));
  // corners() reproduces the input corners (as a set).
  for (const Eigen::Vector3d& q : box.corners()) {
    double best = 1e9;
    for (int r = 0; r < 8; ++r) best = std::min(best, (P.row(r).transpose() - q).norm());
    EXPECT_LT(best, 1e-9);
  }
}

TEST(Obb, CenterIsMiddleOfRangeNotMean) {
  Eigen::MatrixXd P(4, 3);
  P << 0, 0, 0, 1, 0, 0, 2, 0, 0, 9, 0, 0;  // mean x = 3, range middle 4.5
  const Obb box = obb_from_points(P);
  EXPECT_NEAR((box.center - Eigen::Vector3d(4.5, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.half_extents - Eigen::Vector3d(4.5, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.axes.col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(Obb, CornersOrderAndFrameRoundTrip) {
  Obb box;
  box.center = Eigen::Vector3d(1, 2, 3);
  box.axes = generic_rotation();
  box.half_extents = Eigen::Vector3d(0.5, 2, 1);
  const auto cs = box.corners();
  EXPECT_NEAR((cs[0] - box.to_world(-box.half_extents)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cs[7] - box.to_world(box.half_extents)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cs[1] - box.to_world(Eigen::Vector3d(0.5, -2, -1))).norm(), 0.0, 1e-12);
  const Eigen::Vector3d p(-4, 0.5, 7);
  EXPECT_NEAR((box.to_world(box.to_local(p)) - p).norm(), 0.0, 1e-12);
  EXPECT_EQ(box.longest_axis(), 1);
}

TEST(Obb, FromFacesUsesOnlyThoseFacesVertices) {
  Eigen::MatrixXd V(6, 3);
  V << 0, 0, 0, 2, 0, 0, 0, 1, 0, 100, 100, 100, 101, 100, 100, 100, 101, 100;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  const Obb box = obb_from_faces(V, F, {0});
  for (int v = 0; v < 3; ++v) EXPECT_TRUE(box.contains(V.row(v).transpose(), 1e-12));
  EXPECT_FALSE(box.contains(V.row(3).transpose(), 1.0));
  const Obb same = obb_from_points(V, {0, 1, 2});
  EXPECT_NEAR((box.center - same.center).norm(), 0.0, 1e-15);
  EXPECT_THROW(obb_from_faces(V, F, {2}), PreconditionError);
  EXPECT_THROW(obb_from_faces(V, F, {}), PreconditionError);
  EXPECT_THROW(obb_from_points(V, {6}), PreconditionError);
  EXPECT_THROW(obb_from_points(V, std::vector<int>{}), PreconditionError);
}

TEST(Obb, BestAlignedAxis) {
  const Eigen::Matrix3d R = generic_rotation();
  const Obb box =
      obb_from_points(box_corners(Eigen::Vector3d::Zero(), R, Eigen::Vector3d(3, 2, 1)));
  EXPECT_EQ(box.best_aligned_axis(R.col(2) + 0.1 * R.col(0)), 2);
  EXPECT_EQ(box.best_aligned_axis(-R.col(1)), 1);
  EXPECT_THROW(box.best_aligned_axis(Eigen::Vector3d::Zero()), PreconditionError);
}

namespace {
// THESIS-NOTES 7: a near-square flat frame (corners (±1, ±1, ±0.05)) with two extra points
// on one diagonal. In-plane covariance [[0.85, 0.05], [0.05, 0.85]]: eigenvalues 0.9 and 0.8
// (within 15%), so PCA picks the diagonals as axes.
Eigen::MatrixXd near_square_frame() {
  Eigen::MatrixXd P(10, 3);
  P.topRows(8) = box_corners(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                             Eigen::Vector3d(1, 1, 0.05));
  P.row(8) << 0.5, 0.5, 0;
  P.row(9) << -0.5, -0.5, 0;
  return P;
}
}  // namespace

TEST(Obb, NearIsotropicFrameGetsDiagonalAxesAndIsFlaggedAmbiguous) {
  const Obb box = obb_from_points(near_square_frame());
  EXPECT_NEAR((box.variances - Eigen::Vector3d(0.9, 0.8, 0.002)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(box.axes.col(0).dot(Eigen::Vector3d(1, 1, 0).normalized()), 1.0, 1e-12);
  EXPECT_NEAR(box.half_extents[0], std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(box.axes_ambiguous(0, 1));
  EXPECT_FALSE(box.axes_ambiguous(0, 1, 0.1));
  EXPECT_FALSE(box.axes_ambiguous(1, 2));
  // A contact normal along y: the best axis is a diagonal (the artefact of note 7), while the
  // robust direction is y itself, the projection of the query onto the tied plane.
  const Eigen::Vector3d n(0, 1, 0.3);
  EXPECT_NEAR(std::abs(box.axes.col(box.best_aligned_axis(n)).y()), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR((box.best_aligned_direction(n) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  // Not tied: the plain axis, signed toward the query.
  EXPECT_NEAR(
      (box.best_aligned_direction(Eigen::Vector3d(0.1, 0, -1)) - Eigen::Vector3d(0, 0, -1)).norm(),
      0.0, 1e-12);
  // All three tied: the query direction itself.
  Obb iso = box;
  iso.variances = Eigen::Vector3d(1, 1, 1);
  EXPECT_NEAR(
      (iso.best_aligned_direction(Eigen::Vector3d(0, 3, 4)) - Eigen::Vector3d(0, 0.6, 0.8)).norm(),
      0.0, 1e-12);
}

TEST(Obb, RefineTiedAxesTurnsFrameAxesToItsSides) {
  ObbOptions opt;
  opt.refine_tied_axes = true;
  const Obb box = obb_from_points(near_square_frame(), opt);
  Eigen::Vector3d h = box.half_extents;
  std::sort(h.data(), h.data() + 3);
  EXPECT_NEAR((h - Eigen::Vector3d(0.05, 1, 1)).norm(), 0.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(box.axes.col(k).cwiseAbs().maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(box.variances[0], 0.85, 1e-12);
  EXPECT_NEAR(box.variances[1], 0.85, 1e-12);
  EXPECT_NEAR(box.variances[2], 0.002, 1e-12);
  // Off (the default), or with a tolerance that does not tie them, the PCA axes are kept.
  opt.tie_rel_tol = 0.05;
  EXPECT_NEAR(obb_from_points(near_square_frame(), opt).half_extents[0], std::sqrt(2.0), 1e-12);
}

TEST(Obb, RefineTiedSecondAndThirdAxesOfARod) {
  // A rod (±5, ±1, ±1) with two extra points on the yz diagonal: cross-section variances 0.9 and
  // 0.8 (tied), so PCA turns axes 1 and 2 to the diagonals; refinement turns them back.
  Eigen::MatrixXd P(10, 3);
  P.topRows(8) =
      box_corners(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 1, 1));
  P.row(8) << 0, 0.5, 0.5;
  P.row(9) << 0, -0.5, -0.5;
  const Obb plain = obb_from_points(P);
  EXPECT_NEAR((plain.variances - Eigen::Vector3d(20, 0.9, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(plain.half_extents[1], std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(plain.axes_ambiguous(1, 2));
  ObbOptions opt;
  opt.refine_tied_axes = true;
  const Obb box = obb_from_points(P, opt);
  EXPECT_NEAR((box.axes.col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.half_extents - Eigen::Vector3d(5, 1, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(box.axes.col(1).cwiseAbs().maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((box.variances - Eigen::Vector3d(20, 0.85, 0.85)).norm(), 0.0, 1e-12);
}
