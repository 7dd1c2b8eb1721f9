#pragma once
/// Spatial features of an adjacent pair of parts (thesis §4.3.2, eq. 4.4–4.5).
#include <Eigen/Core>

#include "partsynth/geometry/obb.h"

namespace partsynth {

/// Spatial feature order used everywhere (thesis §4.3.2 and Table B.2's columns).
enum SpatialFeature : int { k_vertical = 0, k_horizontal = 1, k_angle = 2, k_scale = 3 };
inline constexpr int k_num_features = 4;
/// Short names of the four features: "d_y", "d_xz", "theta", "s".
const char* feature_name(int feature);

struct SpatialFeatureOptions {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  ///< shapes are upright along this axis
  /// Two PCA eigenvalues within this relative distance make their axes interchangeable
  /// (THESIS-NOTES 7); the axis "best aligned with the contact normal" is then taken inside
  /// their common plane (Obb::best_aligned_direction).
  double isotropy_tolerance = 0.15;
};

/// Bounded relative scale s(p, q) of eq. 4.4–4.5 from the OBB diameters, in (−1, 1].
/// `p_first` says whether p comes first in the label order (L_p < L_q).
/// Precondition: diam_p, diam_q > 0.
double bounded_relative_scale(double diam_p, double diam_q, bool p_first);

/// Inverse of eq. 4.5 and 4.4 (eq. 4.9): the relative scale s_r(p, q) for a bounded scale s.
double relative_scale_from_bounded(double s, bool p_first);

/// Diameter of the box obtained by merging the OBBs of two parts (thesis §4.3.2): the bounding box
/// of both OBBs' corners in the frame of the larger OBB (by diameter; b's on ties). This is
/// orientation-invariant, as §4.3.2's "we do not assume globally aligned shapes" needs
/// (THESIS-NOTES 8), symmetric in the two parts, and equals the axis-aligned merged box when the
/// larger part is axis-aligned.
double merged_box_diameter(const Obb& a, const Obb& b);

/// The angle θ = arccos |u_p · u_q| ∈ [0, π/2] (THESIS-NOTES 3).
double axis_angle(const Eigen::Vector3d& u_p, const Eigen::Vector3d& u_q);

/// Feature vector x = (d_y, d_xz, θ, s) of the pair (p, q), p first in label order (thesis §4.3.2).
/// d = c_p − c_q between OBB centers, split along `up`; both distances are divided by
/// merged_box_diameter(obb_p, obb_q). θ is the angle between the axes of p and q best aligned with
/// the contact normal (Obb::best_aligned_direction); s is eq. 4.4–4.5 with p first.
/// Degenerate boxes (zero diameter) give zero distances and s = 0 instead of NaN.
Eigen::Vector4d spatial_features(const Obb& obb_p, const Obb& obb_q,
                                 const Eigen::Vector3d& contact_normal,
                                 const SpatialFeatureOptions& options = {});

}  // namespace partsynth
