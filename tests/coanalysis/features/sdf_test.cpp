// Shape Diameter Function (thesis §3.1.1, Shapira et al. 2008) with Embree.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/sdf.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

/// E[g(θ)] over area-uniform rays in a 120° cone weighted by 1/θ — the thesis's weighting
/// written out as an integral over the disk radius (midpoint rule, fine grid), the reference the
/// equal-weight importance-sampled rays must reproduce.
template <class G>
double inverse_angle_weighted_mean(G g) {
  const double tan_half = std::tan(std::numbers::pi / 3);
  double num = 0, den = 0;
  const int m = 200000;
  for (int j = 0; j < m; ++j) {
    const double r = (j + 0.5) / m, theta = std::atan(tan_half * r);
    const double w = 2 * r / theta;  // area-uniform density 2r, weight 1/θ
    num += w * g(theta), den += w;
  }
  return num / den;
}

TEST(Sdf, RayDirectionsRealizeTheInverseAngleWeighting) {
  for (const int rays : {25, 1001}) {
    SdfOptions o;
    o.rays = rays;
    const std::vector<Eigen::Vector3d> d = sdf_ray_directions(o);
    ASSERT_EQ(static_cast<int>(d.size()), rays);
    double mean_theta = 0, mean_sec = 0;
    for (const Eigen::Vector3d& v : d) {
      EXPECT_NEAR(v.norm(), 1.0, 1e-12);
      const double theta = std::acos(v.z());
      EXPECT_LE(theta, std::numbers::pi / 3 + 1e-12);  // inside the 120° cone
      mean_theta += theta / rays, mean_sec += 1 / v.z() / rays;
    }
    // Equal-weight rays reproduce the 1/θ-weighted mean angle (0.693 rad) and mean 1/cos θ —
    // the slab's SDF over its thickness (1.430); area-uniform rays without the weighting
    // would give 0.819 and 1.556, uniform-in-radius rays (CGAL's spiral) 0.647 and 1.380.
    const double tol = rays == 25 ? 0.01 : 1e-4;
    EXPECT_NEAR(mean_theta, inverse_angle_weighted_mean([](double t) { return t; }), tol * 0.693);
    EXPECT_NEAR(mean_sec, inverse_angle_weighted_mean([](double t) { return 1 / std::cos(t); }),
                tol * 1.43);
  }
  SdfOptions one;
  one.rays = 1;
  EXPECT_EQ(sdf_ray_directions(one).size(), 1u);
}

TEST(Sdf, RayMeanRejectsLengthsFarFromTheMedian) {
  // Median 1.2, absolute deviations {0.2, 0.1, 0, 0.1, 3.8}: MAD 0.1, limit 0.15 → 1.1, 1.2,
  // 1.3 stay (1.0 and 5.0 go); a standard-deviation rule (σ = 1.54) would keep 1.0 (1.15).
  std::vector<double> a{5.0, 1.0, 1.3, 1.1, 1.2};
  EXPECT_NEAR(sdf_ray_mean(a), 1.2, 1e-12);
  // Even count: median (1 + 2)/2 = 1.5, deviations {0.5, 0.5, 0.5, 8.5} → MAD 0.5, limit 0.75.
  std::vector<double> b{1.0, 2.0, 10.0, 1.0};
  EXPECT_NEAR(sdf_ray_mean(b), 4.0 / 3.0, 1e-12);
  // Over half the rays equal: MAD 0, only those count.
  std::vector<double> c{2.0, 2.0, 2.0, 3.0, 9.0};
  EXPECT_EQ(sdf_ray_mean(c), 2.0);
  std::vector<double> d{0.7};
  EXPECT_EQ(sdf_ray_mean(d), 0.7);
}

TEST(Sdf, ThinSlabMeasuresItsThickness) {
  // 4 × 0.2 × 4 slab: the rays from the big faces cross the slab; within the 120° cone the
  // lengths are 0.2/cos θ (θ <= 60°), the robust weighted mean lies between 0.2 and 0.4.
  const Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 0.1, 2));
  Eigen::VectorXi hit;
  const Eigen::VectorXd s = raw_shape_diameter(m, {}, &hit);
  for (int f = 4; f < 8; ++f) {  // -y and +y faces
    EXPECT_EQ(hit[f], 1);
    EXPECT_GT(s[f], 0.2 - 1e-6);
    EXPECT_LT(s[f], 0.4);
  }
}

TEST(Sdf, SphereIsUniformAndAboutTheDiameter) {
  const Mesh m = icosphere(3, 2.0);
  Eigen::VectorXi hit;
  const Eigen::VectorXd s = raw_shape_diameter(m, {}, &hit);
  EXPECT_EQ(hit.sum(), m.F.rows());
  // Chords at angle θ to the normal have length 2·2·cos θ; θ <= 60°.
  EXPECT_GT(s.minCoeff(), 2.0);
  EXPECT_LT(s.maxCoeff(), 4.0);
  EXPECT_LT((s.maxCoeff() - s.minCoeff()) / s.mean(), 0.05);
  const Eigen::VectorXd f = sdf_feature(m, {});
  EXPECT_NEAR(f.maxCoeff(), 1.0, 1e-12);
}

TEST(Sdf, ThinCylinderIsThinnerThanThickOne) {
  const Mesh thin = cylinder(0.1, 1.0, 24, 10);
  const Mesh thick = cylinder(0.4, 1.0, 24, 10);
  const Eigen::VectorXd a = raw_shape_diameter(thin, {}), b = raw_shape_diameter(thick, {});
  // Side faces only (the first 2·24·10).
  EXPECT_LT(a.head(480).mean() * 3, b.head(480).mean());
}

TEST(Sdf, InsideOutHitsAreIgnoredAndOpenMeshesFallBack) {
  // An open grid: no ray hits anything → every face gets the fallback (0: no value at all).
  const Mesh g = grid(4);
  Eigen::VectorXi hit;
  raw_shape_diameter(g, {}, &hit);
  EXPECT_EQ(hit.sum(), 0);
  const Eigen::VectorXd f = sdf_feature(g, {});
  EXPECT_TRUE(f.allFinite());
  EXPECT_EQ(f.cwiseAbs().maxCoeff(), 0.0);
  // A box with one face removed: the faces opposite the hole still see the far wall; the rest
  // of the values are filled from neighbours.
  Mesh b = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  Mesh open{b.V, b.F.bottomRows(11)};
  const Eigen::VectorXd s = sdf_feature(open, {});
  EXPECT_TRUE(s.allFinite());
  EXPECT_GT(s.minCoeff(), 0.0);
}

}  // namespace
}  // namespace partsynth
