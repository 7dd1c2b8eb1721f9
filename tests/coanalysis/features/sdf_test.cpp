// Shape Diameter Function (thesis §3.1.1, Shapira et al. 2008) with Embree.
#include <cmath>

#include <gtest/gtest.h>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/sdf.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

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
