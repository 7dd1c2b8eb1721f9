// Angle-deficit Gaussian curvature (thesis §3.1.1) and the conformal factor (eq. 3.1).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/conformal_factor.h"
#include "partsynth/coanalysis/features/gaussian_curvature.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;
constexpr double pi = std::numbers::pi;

TEST(GaussianCurvature, CubeCornersHaveDeficitPiOverTwo) {
  const Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());  // 2×2×2 cube
  const Eigen::VectorXd d = vertex_angle_deficits(m);
  for (int v = 0; v < 8; ++v) EXPECT_NEAR(d[v], pi / 2, 1e-12);
  // Curvature density: each corner's incident triangles (4 or 5 of area 2 each... ) → area/3.
  const Eigen::VectorXd k = vertex_gaussian_curvature(m);
  double total = 0;
  for (int v = 0; v < 8; ++v) {
    EXPECT_GT(k[v], 0);
    total += d[v];
  }
  EXPECT_NEAR(total, 4 * pi, 1e-12);  // Gauss–Bonnet
}

TEST(GaussianCurvature, RegularTetrahedronHasDeficitPi) {
  const Mesh m = tetrahedron();
  const Eigen::VectorXd d = vertex_angle_deficits(m);
  const Eigen::VectorXd k = vertex_gaussian_curvature(m);
  const double face_area = std::sqrt(3.0) / 4 * 8;  // edge length 2√2
  for (int v = 0; v < 4; ++v) {
    EXPECT_NEAR(d[v], pi, 1e-12);
    EXPECT_NEAR(k[v], pi / face_area, 1e-12);  // 3 faces · area/3
  }
}

TEST(GaussianCurvature, GaussBonnetOnClosedSurfaces) {
  for (const Mesh& m : {icosphere(2), cylinder(0.5, 1.0, 12, 5), tetrahedron()})
    EXPECT_NEAR(vertex_angle_deficits(m).sum(), 4 * pi, 1e-9);
  // Two spheres: χ = 4.
  EXPECT_NEAR(
      vertex_angle_deficits(concat(icosphere(1), icosphere(1, 1, Eigen::Vector3d(3, 0, 0)))).sum(),
      8 * pi, 1e-9);
}

TEST(GaussianCurvature, OpenGridUsesBoundaryDeficits) {
  const Mesh m = grid(3);
  const Eigen::VectorXd d = vertex_angle_deficits(m);
  EXPECT_NEAR(d.sum(), 2 * pi, 1e-9);  // disk: χ = 1
  for (int v = 0; v < d.size(); ++v) {
    const double x = m.V(v, 0), z = m.V(v, 2);
    const bool corner = (x == 0 || x == 1) && (z == 0 || z == 1);
    if (!corner) {
      EXPECT_NEAR(d[v], 0, 1e-12) << v;
    } else {
      EXPECT_NEAR(d[v], pi / 2, 1e-12) << v;
    }
  }
}

TEST(GaussianCurvature, FeatureIsOneLogUnitOnASphere) {
  // K·A/4π = 1 on a round sphere → log(2), whatever the radius.
  for (double r : {0.1, 1.0, 30.0}) {
    const Eigen::VectorXd f = gaussian_curvature_feature(icosphere(3, r));
    EXPECT_NEAR(f.mean(), std::log(2.0), 0.02) << r;
  }
}

TEST(ConformalFactor, SphereIsNearlyConstant) {
  const Mesh m = icosphere(3);
  const ConformalFactorResult r = vertex_conformal_factor(m);
  ASSERT_TRUE(r.solved);
  // K^t ≈ K^o on an icosphere: small right-hand side, nearly constant Φ.
  EXPECT_LT(r.phi.cwiseAbs().maxCoeff(), 0.05);
  EXPECT_NEAR(r.rhs.sum(), 0, 1e-9);
}

TEST(ConformalFactor, SolveResidualIsTiny) {
  for (const Mesh& m :
       {cylinder(0.3, 2.0, 24, 20), box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3)),
        concat(icosphere(2), cylinder(0.3, 1.0, 12, 6))}) {
    const ConformalFactorResult r = vertex_conformal_factor(m);
    ASSERT_TRUE(r.solved);
    const double res = (r.L * r.phi - r.rhs).norm() / std::max(1e-300, r.rhs.norm());
    EXPECT_LT(res, 1e-8);
  }
}

TEST(ConformalFactor, CylinderCapsAndMiddleDiffer) {
  // The curvature of a capped cylinder sits on the rims: Φ is not constant, varies with height.
  const Mesh m = cylinder(0.2, 2.0, 24, 40);
  const Eigen::VectorXd f = conformal_factor_feature(m);
  EXPECT_GT(f.maxCoeff() - f.minCoeff(), 0.1);
}

}  // namespace
}  // namespace partsynth
