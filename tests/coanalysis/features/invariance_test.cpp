// Normalized features are invariant under rotation, translation and uniform scale; symmetric
// shapes give symmetric values.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/sample/generate.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

/// A sample chair with its vertices jittered (deterministically) so that no two distances tie:
/// farthest-point sampling then picks the same vertices however the chair is moved.
Shape sample_chair() {
  const auto fam = sample::Family::chairs;
  Shape s = sample::generate_shape(fam, 7, 3, 12, sample::family_labels(fam));
  for (int v = 0; v < s.mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) s.mesh.V(v, k) += 1e-3 * std::sin(12.9898 * v + 78.233 * k);
  return s;
}

TEST(FeatureInvariance, RigidMotionAndUniformScale) {
  const Shape chair = sample_chair();
  FeatureOptions o;
  o.weights["sc"] = 0;  // categorical; checked through its histograms below
  const FaceFeatures a = compute_shape_features(chair.mesh, o);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Mesh moved = chair.mesh;
  for (int v = 0; v < moved.V.rows(); ++v)
    moved.V.row(v) =
        (3.5 * (R * chair.mesh.V.row(v).transpose()) + Eigen::Vector3d(10, -4, 2)).transpose();
  FeatureOptions p = o;
  p.up = R * o.up;
  const FaceFeatures b = compute_shape_features(moved, p);
  ASSERT_EQ(a.names, b.names);
  for (int c = 0; c < a.num_features(); ++c) {
    const double range = std::max(1e-9, a.values.col(c).maxCoeff() - a.values.col(c).minCoeff());
    const Eigen::ArrayXd err = (a.values.col(c) - b.values.col(c)).array().abs() / range;
    if (a.names[c] == "sdf") {
      // Float ray casting: a ray grazing an edge or a coincident surface may flip between hit
      // and miss, so a few faces differ; the field as a whole does not.
      EXPECT_LT(err.mean(), 0.01) << a.names[c];
      EXPECT_LT((err > 0.05).count(), a.num_faces() / 20) << a.names[c];
    } else {
      EXPECT_LT(err.maxCoeff(), 1e-5) << a.names[c];  // round-off only
    }
  }
}

TEST(FeatureInvariance, ShapeContextHistogramsAreInvariant) {
  const Shape chair = sample_chair();
  FeatureOptions o;
  const FaceFeatures a = compute_shape_features(chair.mesh, o);
  Mesh moved = chair.mesh;
  moved.V = (moved.V * 0.25).rowwise() + Eigen::RowVector3d(1, 2, 3);
  const FaceFeatures b = compute_shape_features(moved, o);
  EXPECT_LT((a.sc_histograms - b.sc_histograms).cwiseAbs().maxCoeff(), 1e-4);
  // Rows sum to 1.
  EXPECT_LT((a.sc_histograms.rowwise().sum().array() - 1).abs().maxCoeff(), 1e-4);
}

TEST(FeatureInvariance, MirrorSymmetricBoxGivesMirroredValues) {
  // A box is symmetric under x → −x; its faces come in mirrored pairs (−x side ↔ +x side).
  const Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 0.5));
  FeatureOptions o;
  o.weights["sc"] = 0;
  const FaceFeatures f = compute_shape_features(m, o);
  // Faces 8,9 (−x) and 10,11 (+x) are mirror images with the same up-relation.
  for (int c = 0; c < f.num_features(); ++c) {
    const double a = f.values(8, c) + f.values(9, c), b = f.values(10, c) + f.values(11, c);
    // SDF: the ray spirals of mirrored faces are mirror images, not the same rays.
    EXPECT_NEAR(a, b, 1e-6 + (f.names[c] == "sdf" ? 0.1 : 0.02) * std::abs(a)) << f.names[c];
  }
}

TEST(FeatureInvariance, CylinderValuesDependOnHeightOnly) {
  const Mesh m = cylinder(0.3, 2.0, 24, 12);
  FeatureOptions o;
  o.weights["sc"] = 0;
  const FaceFeatures f = compute_shape_features(m, o);
  // Side faces of one ring (same height) share values, up to the sampling of the AGD sources.
  for (int c = 0; c < f.num_features(); ++c) {
    const std::string& n = f.names[c];
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < 24; ++i)
      lo = std::min(lo, f.values(2 * (5 * 24 + i), c)),
      hi = std::max(hi, f.values(2 * (5 * 24 + i), c));
    const double range = std::max(1e-9, f.values.col(c).maxCoeff() - f.values.col(c).minCoeff());
    EXPECT_LT((hi - lo) / range, n == "agd" ? 0.05 : 0.02) << n;
  }
}

}  // namespace
}  // namespace partsynth
