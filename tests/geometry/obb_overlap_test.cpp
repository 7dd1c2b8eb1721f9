#include "partsynth/geometry/obb_overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "partsynth/core/error.h"

using namespace partsynth;

namespace {
Obb make_box(const Eigen::Vector3d& c, const Eigen::Matrix3d& axes, const Eigen::Vector3d& h) {
  Obb b;
  b.center = c;
  b.axes = axes;
  b.half_extents = h;
  return b;
}

Obb unit_cube(const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  return make_box(c, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones());
}

/// Whether the corner projections of a and b on `axis` are disjoint (independent of the SAT code).
bool separated_on(const Obb& a, const Obb& b, const Eigen::Vector3d& axis) {
  double alo = std::numeric_limits<double>::infinity(), ahi = -alo, blo = alo, bhi = -alo;
  for (const auto& p : a.corners()) {
    alo = std::min(alo, axis.dot(p));
    ahi = std::max(ahi, axis.dot(p));
  }
  for (const auto& p : b.corners()) {
    blo = std::min(blo, axis.dot(p));
    bhi = std::max(bhi, axis.dot(p));
  }
  return ahi < blo || bhi < alo;
}

bool face_axes_separate(const Obb& a, const Obb& b) {
  for (int k = 0; k < 3; ++k)
    if (separated_on(a, b, a.axes.col(k)) || separated_on(a, b, b.axes.col(k))) return true;
  return false;
}

/// Edge-to-edge configuration: b's ridge (an edge along d = (0,1,-1)/√2) faces a's edge along x
/// at (·, 1, 1), approaching along n = (0,1,1)/√2, with gap g along n. Only x × d = n separates.
Obb ridge_box(double g) {
  const double r2 = std::sqrt(2.0);
  const Eigen::Vector3d n = Eigen::Vector3d(0, 1, 1) / r2, d = Eigen::Vector3d(0, 1, -1) / r2;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  Eigen::Matrix3d B;
  B.col(0) = d;
  B.col(1) = (n + ex) / r2;
  B.col(2) = (ex - n) / r2;  // = col0 × col1
  return make_box((2 * r2 + g) * n, B, Eigen::Vector3d::Ones());
}
}  // namespace

TEST(ObbOverlap, IdenticalAndFarApart) {
  EXPECT_TRUE(obbs_overlap(unit_cube(), unit_cube()));
  EXPECT_EQ(obb_separating_axis(unit_cube(), unit_cube(Eigen::Vector3d(0, 3, 0))), 1);
  EXPECT_FALSE(obbs_overlap(unit_cube(), unit_cube(Eigen::Vector3d(0, 0, -2.5))));
}

TEST(ObbOverlap, OnlyAFaceAxisOfTheSecondBoxSeparates) {
  // b: unit cube turned 45° about z at (2.3, 2.3, 0). On a's x and y axes b reaches down to
  // 2.3 − √2 < 1 (overlap); b's first axis (1,1,0)/√2 separates: 2.3·√2 > √2 + 1.
  const Obb a = unit_cube();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Obb b = make_box(Eigen::Vector3d(2.3, 2.3, 0), R, Eigen::Vector3d::Ones());
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(separated_on(a, b, a.axes.col(k)));
  EXPECT_TRUE(separated_on(a, b, R.col(0)));
  EXPECT_EQ(obb_separating_axis(a, b), 3);
  EXPECT_FALSE(obbs_overlap(a, b));
  EXPECT_FALSE(obbs_overlap(b, a));
  EXPECT_TRUE(obbs_overlap(a, make_box(Eigen::Vector3d(1.7, 1.7, 0), R, Eigen::Vector3d::Ones())));
}

TEST(ObbOverlap, OnlyAnEdgeEdgeAxisSeparates) {
  const Obb a = unit_cube();
  const Obb b = ridge_box(0.1);
  EXPECT_FALSE(face_axes_separate(a, b));  // none of the 6 face axes separates ...
  EXPECT_TRUE(separated_on(a, b, Eigen::Vector3d(0, 1, 1).normalized()));  // ... x × d does
  EXPECT_EQ(obb_separating_axis(a, b), 6);  // a.axes.col(0) × b.axes.col(0)
  EXPECT_FALSE(obbs_overlap(a, b));
  EXPECT_FALSE(obbs_overlap(b, a));
  EXPECT_TRUE(obbs_overlap(a, ridge_box(-0.1)));
  EXPECT_TRUE(obbs_overlap(a, ridge_box(0.0)));  // ridges touching
  // Margin m grows both projections on n by √2·m each: overlap iff 2√2·m >= g.
  EXPECT_FALSE(obbs_overlap(a, ridge_box(0.1), 0.034));
  EXPECT_TRUE(obbs_overlap(a, ridge_box(0.1), 0.036));
}

TEST(ObbOverlap, TouchingBoxesAndMargin) {
  const Obb a = unit_cube();
  EXPECT_TRUE(obbs_overlap(a, unit_cube(Eigen::Vector3d(2, 0, 0))));  // face contact counts
  const Obb b = unit_cube(Eigen::Vector3d(2.01, 0, 0));               // gap 0.01
  EXPECT_FALSE(obbs_overlap(a, b));
  EXPECT_EQ(obb_separating_axis(a, b), 0);
  EXPECT_FALSE(obbs_overlap(a, b, 0.004));  // grows the gap by 2·0.004 only
  EXPECT_TRUE(obbs_overlap(a, b, 0.006));
  EXPECT_THROW(obbs_overlap(a, b, -1.0), PreconditionError);
}

TEST(ObbOverlap, NearlyParallelBoxesDoNotSeparateByRounding) {
  const Obb a = make_box(Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Identity(),
                         Eigen::Vector3d(5, 1, 0));  // flat box
  for (double ang : {1e-15, 1e-12, 1e-9}) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(ang, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
    EXPECT_TRUE(obbs_overlap(a, make_box(Eigen::Vector3d(9.9, 0, 0), R, Eigen::Vector3d(5, 1, 0))));
    EXPECT_FALSE(
        obbs_overlap(a, make_box(Eigen::Vector3d(10.1, 0, 0), R, Eigen::Vector3d(5, 1, 0))));
  }
}
