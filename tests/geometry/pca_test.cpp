#include "partsynth/geometry/pca.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "geometry_test_meshes.h"
#include "partsynth/core/error.h"

using namespace partsynth;
using partsynth::testing::box_corners;
using partsynth::testing::generic_rotation;

namespace {
void expect_vec(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol = 1e-12) {
  EXPECT_NEAR((got - want).norm(), 0.0, tol)
      << "got " << got.transpose() << " want " << want.transpose();
}
}  // namespace

TEST(Pca3, RotatedBoxCornersGiveRotationColumnsAndSquaredHalfExtents) {
  // Corners of a box with half extents (3, 2, 1): the population covariance is diag(9, 4, 1)
  // in the box frame.
  const Eigen::Matrix3d R = generic_rotation();
  const Eigen::Vector3d c(1, -2, 5);
  const Pca3 p = pca3(box_corners(c, R, Eigen::Vector3d(3, 2, 1)));
  expect_vec(p.mean, c);
  expect_vec(p.eigenvalues, Eigen::Vector3d(9, 4, 1), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(p.axes.col(k).dot(R.col(k))), 1.0, 1e-12);
  EXPECT_NEAR(p.axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((p.axes.transpose() * p.axes - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(Pca3, SignConventionMakesLargestComponentPositiveAndThirdTheCross) {
  // Rotation by 150° about z: R's columns are (-c, s, 0), (-s, -c, 0), (0, 0, 1) with
  // c = cos 30°, s = sin 30°. The convention flips both in-plane columns.
  const double c = std::cos(M_PI / 6), s = 0.5;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(5 * M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Pca3 p = pca3(box_corners(Eigen::Vector3d::Zero(), R, Eigen::Vector3d(3, 2, 1)));
  expect_vec(p.axes.col(0), Eigen::Vector3d(c, -s, 0));
  expect_vec(p.axes.col(1), Eigen::Vector3d(s, c, 0));
  expect_vec(p.axes.col(2), Eigen::Vector3d(0, 0, 1));
  // Rotation by 30°: columns already follow the convention.
  const Eigen::Matrix3d R30 =
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Pca3 q = pca3(box_corners(Eigen::Vector3d::Zero(), R30, Eigen::Vector3d(3, 2, 1)));
  expect_vec(q.axes.col(0), Eigen::Vector3d(c, s, 0));
  expect_vec(q.axes.col(1), Eigen::Vector3d(-s, c, 0));
  expect_vec(q.axes.col(2), Eigen::Vector3d(0, 0, 1));
}

TEST(Pca3, RotatedEllipsoidVerticesGiveKnownEigenvalues) {
  // The 6 vertices ±a·u0, ±b·u1, ±c·u2 of an ellipsoid: eigenvalues a²/3, b²/3, c²/3.
  const Eigen::Matrix3d R = generic_rotation();
  const Eigen::Vector3d h(3, 2, 1), c(0.5, 0.25, -4);
  Eigen::MatrixXd P(6, 3);
  for (int k = 0; k < 3; ++k) {
    P.row(2 * k) = (c + h[k] * R.col(k)).transpose();
    P.row(2 * k + 1) = (c - h[k] * R.col(k)).transpose();
  }
  const Pca3 p = pca3(P);
  expect_vec(p.eigenvalues, Eigen::Vector3d(3, 4.0 / 3, 1.0 / 3));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(p.axes.col(k).dot(R.col(k))), 1.0, 1e-12);
  expect_vec(p.mean, c);
}

TEST(Pca3, IndexOverloadMatchesSubmatrixAndCountsRepeats) {
  const Eigen::MatrixXd P =
      box_corners(Eigen::Vector3d(1, 1, 1), generic_rotation(), Eigen::Vector3d(3, 2, 1));
  Eigen::MatrixXd big(10, 3);
  big.setConstant(100.0);  // rows 0 and 9 are not used
  big.middleRows(1, 8) = P;
  std::vector<int> rows{1, 2, 3, 4, 5, 6, 7, 8};
  const Pca3 a = pca3(big, rows), b = pca3(P);
  EXPECT_NEAR((a.axes - b.axes).norm(), 0.0, 1e-12);
  expect_vec(a.eigenvalues, b.eigenvalues);
  // Repeating a row weighs it: mean moves toward it.
  rows.push_back(1);
  EXPECT_GT((pca3(big, rows).mean - b.mean).norm(), 0.1);
}

TEST(Pca3, SinglePointGivesIdentityAndZeros) {
  Eigen::MatrixXd P(3, 3);
  P << 0.1, 0.2, 0.3, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3;
  const Pca3 p = pca3(P);
  EXPECT_EQ(p.axes, Eigen::Matrix3d::Identity());
  EXPECT_EQ(p.eigenvalues, Eigen::Vector3d::Zero());
  expect_vec(p.mean, Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(Pca3, CollinearPointsGetCanonicalCompletion) {
  // Points t·(0.6, 0.8, 0) + (1, 2, 3), t = -2..2: variance (4+1+0+1+4)/5 = 2 along the line.
  Eigen::MatrixXd P(5, 3);
  for (int t = -2; t <= 2; ++t) P.row(t + 2) << 1 + 0.6 * t, 2 + 0.8 * t, 3;
  const Pca3 p = pca3(P);
  EXPECT_NEAR(p.eigenvalues[0], 2.0, 1e-12);
  EXPECT_EQ(p.eigenvalues[1], 0.0);
  EXPECT_EQ(p.eigenvalues[2], 0.0);
  expect_vec(p.axes.col(0), Eigen::Vector3d(0.6, 0.8, 0));
  // Completion: axis0 × e_z (z is least aligned with the line) = (0.8, -0.6, 0).
  expect_vec(p.axes.col(1), Eigen::Vector3d(0.8, -0.6, 0));
  expect_vec(p.axes.col(2), Eigen::Vector3d(0, 0, -1));
}

TEST(Pca3, CoplanarPointsHavePlaneNormalAsThirdAxis) {
  Eigen::MatrixXd P(4, 3);
  P << 2, 1, 5, -2, 1, 5, 2, -1, 5, -2, -1, 5;
  const Pca3 p = pca3(P);
  expect_vec(p.eigenvalues, Eigen::Vector3d(4, 1, 0));
  EXPECT_EQ(p.eigenvalues[2], 0.0);
  expect_vec(p.axes.col(0), Eigen::Vector3d(1, 0, 0));
  expect_vec(p.axes.col(1), Eigen::Vector3d(0, 1, 0));
  expect_vec(p.axes.col(2), Eigen::Vector3d(0, 0, 1));
}

TEST(Pca3, AxesAmbiguousComparesRelativeEigenvalueGap) {
  Pca3 p;
  p.eigenvalues << 1.0, 0.9, 0.1;
  EXPECT_TRUE(axes_ambiguous(p, 0, 1));  // 0.1 <= 0.15·1
  EXPECT_FALSE(axes_ambiguous(p, 0, 1, 0.05));
  EXPECT_FALSE(axes_ambiguous(p, 1, 2));
  EXPECT_TRUE(axes_ambiguous(p, 2, 2));
  p.eigenvalues << 1.0, 0.0, 0.0;
  EXPECT_TRUE(axes_ambiguous(p, 1, 2));  // a rod: its cross-section axes are arbitrary
  EXPECT_THROW(axes_ambiguous(p, 0, 3), PreconditionError);
  EXPECT_THROW(axes_ambiguous(p, 0, 1, -1.0), PreconditionError);
}

TEST(Pca3, RejectsBadInput) {
  EXPECT_THROW(pca3(Eigen::MatrixXd(0, 3)), PreconditionError);
  EXPECT_THROW(pca3(Eigen::MatrixXd::Zero(4, 2)), PreconditionError);
  EXPECT_THROW(pca3(Eigen::MatrixXd::Zero(4, 3), std::vector<int>{}), PreconditionError);
  EXPECT_THROW(pca3(Eigen::MatrixXd::Zero(4, 3), std::vector<int>{0, 4}), PreconditionError);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(3, 3);
  P(1, 1) = std::nan("");
  EXPECT_THROW(pca3(P), PreconditionError);
}
