#pragma once
/// Similarity transforms (rotation, uniform scale, translation, optionally a mirror) of points,
/// OBBs and meshes: how the exploration stage moves OBBs (thesis §4.4.1) and parts (§4.4.2, §4.5).
#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/obb.h"

namespace partsynth {

/// x ↦ scale · rotation · x + translation. `rotation` is orthogonal; det = −1 means the transform
/// mirrors (only the part exchange of §4.5 mirrors; edits and copies are rigid plus scale).
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  /// The image of point x.
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return scale * (rotation * x) + translation;
  }
  /// True when the transform mirrors (det(rotation) < 0).
  bool mirrored() const { return rotation.determinant() < 0.0; }
  /// This transform after `first`: x ↦ this(first(x)).
  Similarity after(const Similarity& first) const;
  /// The inverse transform (scale > 0).
  Similarity inverse() const;
  /// 4 by 4 homogeneous matrix (column vectors).
  Eigen::Matrix4d matrix() const;

  /// Scale `s` about `center`, then rotate by R about `center`, then translate by t.
  static Similarity about(const Eigen::Vector3d& center, double s, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& t = Eigen::Vector3d::Zero());
};

/// The image of an OBB: center mapped, axes rotated, half extents and variances scaled (by scale
/// and scale²). A mirroring transform negates the third axis so the axes stay right-handed (the
/// box is symmetric, so it is the same set of points).
Obb transform_obb(const Obb& obb, const Similarity& T);

/// Map the rows of V (#V by 3) in place.
void transform_points(Eigen::MatrixXd& V, const Similarity& T);

/// The rotation by `angle` (radians) about the unit `axis` (right-hand rule).
Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& axis, double angle);

/// The similarity of a 4×4 homogeneous matrix (a viewer's gizmo, e.g. three.js Matrix4): the
/// bottom row must be (0, 0, 0, 1) and the upper 3×3 block a positive uniform scale times a
/// rotation, each within `tolerance`. Single-precision input is accepted: the rotation is the
/// nearest orthonormal matrix (polar decomposition via the SVD).
/// @throws UsageError naming what is wrong (the matrix comes from a script or a viewer).
Similarity similarity_from_matrix(const Eigen::Matrix4d& M, double tolerance = 1e-4);

/// True when T is rigid plus a positive uniform scale: rotation orthonormal with det +1 (within
/// 1e-9), scale > 0 and finite, translation finite.
bool is_rigid_plus_scale(const Similarity& T);

}  // namespace partsynth
