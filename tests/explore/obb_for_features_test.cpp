// eq. 4.8–4.9 and the rotation of §4.4.1 on hand-made boxes with exact expected numbers.
#include "partsynth/explore/obb_for_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_meshes.h"

namespace partsynth {
namespace {

Obb box(const Eigen::Vector3d& c, const Eigen::Vector3d& h,
        const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Obb b;
  b.center = c;
  b.axes = R;
  b.half_extents = h;
  b.variances = h.cwiseProduct(h) / 3.0;  // distinct extents: no tied axes
  return b;
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();

// q is a large box; p a small one well inside q's extent, so the merged-box diameter stays q's
// diameter (6) while p moves: the translation of eq. 4.8 is then exactly Δd·6.
TEST(ObbForFeatures, TranslationIsEq48InWorldUnits) {
  const Obb q = box({0, 0, 0}, {2, 1, 1.9});
  const Obb p = box({1, 0.5, 0}, {0.1, 0.12, 0.08});
  const double D = merged_box_diameter(p, q);
  ASSERT_NEAR(D, 2 * std::sqrt(4 + 1 + 1.9 * 1.9), 1e-12);
  const Eigen::Vector4d x0 = spatial_features(p, q, kUp);
  EXPECT_NEAR(x0[0], 0.5 / D, 1e-15);
  EXPECT_NEAR(x0[1], 1.0 / D, 1e-15);
  Eigen::Vector4d target = x0;
  target[0] += 0.05;  // Δd_y
  target[1] += 0.1;   // Δd_xz
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d(1, 1, 0), target);
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.obb.center.x(), 1.0 + 0.1 * D, 1e-12);
  EXPECT_NEAR(m.obb.center.y(), 0.5 + 0.05 * D, 1e-12);
  EXPECT_NEAR(m.obb.center.z(), 0.0, 1e-12);
  EXPECT_NEAR((m.obb.half_extents - p.half_extents).norm(), 0.0, 1e-15);  // no scale change
  EXPECT_NEAR((m.features - target).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  // The transform maps the base box onto the moved one.
  EXPECT_NEAR((m.transform.apply(p.center) - m.obb.center).norm(), 0.0, 1e-12);
}

// d_y is signed (d = c_p − c_q): raising d_y moves p up even when p is below q. The thesis's
// Δd_y·d_y/|d_y| would move it down; we follow the feature's sign.
TEST(ObbForFeatures, VerticalMoveFollowsTheSignedFeature) {
  const Obb q = box({0, 0, 0}, {2, 1, 1.9});
  const Obb p = box({0.5, -0.5, 0}, {0.1, 0.12, 0.08});
  const double D = merged_box_diameter(p, q);
  Eigen::Vector4d target = spatial_features(p, q, kUp);
  target[0] += 0.02;
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d::Zero(), target);
  EXPECT_NEAR(m.obb.center.y(), -0.5 + 0.02 * D, 1e-12);
}

// eq. 4.9: the box of p is scaled by s'_r / s_r about its center.
TEST(ObbForFeatures, ScaleIsEq49) {
  const Obb q = box({0, 0, 0}, {2, 1, 1.9});
  const Obb p = box({1, 0.5, 0}, {0.1, 0.12, 0.08});
  const Eigen::Vector4d x0 = spatial_features(p, q, kUp);
  const double s_r = p.diameter() / q.diameter();
  EXPECT_NEAR(x0[3], s_r - 1.0, 1e-15);  // eq. 4.5, s_o < 1
  for (double s_new : {-0.8, -0.2, 0.3, 0.75}) {
    Eigen::Vector4d target = x0;
    target[3] = s_new;
    const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d::Zero(), target);
    const double s_o = s_new > 0 ? 1.0 / (1.0 - s_new) : 1.0 + s_new;  // eq. 4.9, L_p < L_q
    EXPECT_NEAR(m.transform.scale, s_o / s_r, 1e-12) << s_new;
    EXPECT_NEAR(m.obb.diameter() / q.diameter(), s_o, 1e-12) << s_new;
    EXPECT_NEAR(m.features[3], s_new, 1e-12) << s_new;
    // The distances are kept even though the merged box changed size.
    EXPECT_NEAR(m.features[0], x0[0], 1e-12) << s_new;
    EXPECT_NEAR(m.features[1], x0[1], 1e-12) << s_new;
  }
}

// Moving q instead of p (the edge selected the other way round): s_r(p, q) = d_p/d_q with q scaled.
TEST(ObbForFeatures, MovingQScalesQ) {
  const Obb p = box({0, 1.2, 0}, {0.5, 0.1, 0.4});
  const Obb q = box({0, 0, 0}, {0.1, 1.0, 0.12});
  Eigen::Vector4d target = spatial_features(p, q, kUp);
  target[3] = 0.2;  // p larger than q: s_o = 1 / (1 − 0.2) = 1.25 = d_p / d_q
  target[0] += 0.05;
  const FeatureMove m = obb_for_features(q, p, false, kUp, Eigen::Vector3d(0, 1.1, 0), target);
  EXPECT_NEAR(p.diameter() / m.obb.diameter(), 1.25, 1e-12);
  EXPECT_NEAR((m.features - target).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR((p.center - m.obb.center).y(), target[0] * merged_box_diameter(p, m.obb), 1e-12);
}

// Rotation by Δθ about u_q × u_p: p is tilted by α about z against q; the contact normal is up.
TEST(ObbForFeatures, RotationByDeltaThetaAboutUqCrossUp) {
  const double alpha = 0.3;
  const Eigen::Matrix3d Rp = testing::rotation_z(alpha);
  const Obb q = box({0, 0, 0}, {2, 0.2, 1.5});
  const Obb p = box({0.4, 0.8, 0}, {0.1, 0.6, 0.15}, Rp);  // long axis (y) tilted by α
  const Eigen::Vector4d x0 = spatial_features(p, q, kUp);
  EXPECT_NEAR(x0[2], alpha, 1e-12);
  Eigen::Vector4d target = x0;
  target[2] = alpha + 0.1;
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d(0.3, 0.2, 0), target);
  EXPECT_FALSE(m.rotation_skipped);
  // u_q = y, u_p = Rz(α) y, axis u_q × u_p = −z·sin α (normalised −z): p turns further away.
  const Eigen::Matrix3d expected = testing::rotation_z(alpha + 0.1);
  EXPECT_NEAR((m.obb.axes.col(1) - expected.col(1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.obb.axes.col(0) - expected.col(0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.features[2], alpha + 0.1, 1e-12);
  EXPECT_NEAR((m.features - target).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(m.transform.scale, 1.0, 1e-15);
}

TEST(ObbForFeatures, RotationSkippedWhenAxesParallel) {
  const Obb q = box({0, 0, 0}, {2, 0.2, 1.5});
  const Obb p = box({0.4, 0.8, 0}, {0.1, 0.6, 0.15});
  Eigen::Vector4d target = spatial_features(p, q, kUp);
  ASSERT_NEAR(target[2], 0.0, 1e-15);
  target[2] = 0.2;
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d::Zero(), target);
  EXPECT_TRUE(m.rotation_skipped);
  EXPECT_NEAR((m.obb.axes - p.axes).norm(), 0.0, 1e-15);
}

// A near-isotropic box (tied variances): the best-aligned direction is not a turned axis; the
// secant solve still hits the target angle.
TEST(ObbForFeatures, TiedAxesStillReachTargetAngle) {
  const Obb q = box({0, 0, 0}, {2, 0.2, 1.5});
  Obb p = box({0.4, 0.8, 0}, {0.3, 0.31, 0.1},
              testing::rotation_z(0.2) *
                  Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix());
  p.variances = Eigen::Vector3d(0.03, 0.0295, 0.003);  // axes 0 and 1 tied
  const Eigen::Vector4d x0 = spatial_features(p, q, kUp);
  Eigen::Vector4d target = x0;
  target[2] = x0[2] + 0.15;
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d::Zero(), target);
  EXPECT_NEAR(m.features[2], target[2], 1e-10);
}

TEST(ObbForFeatures, HorizontalFallbackWhenCentersAreStacked) {
  const Obb q = box({0, 0, 0}, {2, 0.2, 1.5});
  const Obb p = box({0, 1.0, 0}, {0.1, 0.6, 0.15});
  Eigen::Vector4d target = spatial_features(p, q, kUp);
  ASSERT_NEAR(target[1], 0.0, 1e-15);
  target[1] = 0.1;
  const FeatureMove m = obb_for_features(p, q, true, kUp, Eigen::Vector3d::Zero(), target);
  EXPECT_TRUE(m.horizontal_fallback);
  EXPECT_NEAR(m.features[1], 0.1, 1e-12);
  EXPECT_NEAR(m.obb.center.z(), 0.0, 1e-12);  // along q's first axis (x)
}

}  // namespace
}  // namespace partsynth
