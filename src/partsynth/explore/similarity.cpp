#include "partsynth/explore/similarity.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

#include "partsynth/core/error.h"

namespace partsynth {

Similarity Similarity::after(const Similarity& first) const {
  Similarity out;
  out.scale = scale * first.scale;
  out.rotation = rotation * first.rotation;
  out.translation = scale * (rotation * first.translation) + translation;
  return out;
}

Similarity Similarity::inverse() const {
  Similarity out;
  out.scale = 1.0 / scale;
  out.rotation = rotation.transpose();
  out.translation = -(out.scale * (out.rotation * translation));
  return out;
}

Eigen::Matrix4d Similarity::matrix() const {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = scale * rotation;
  M.topRightCorner<3, 1>() = translation;
  return M;
}

Similarity Similarity::about(const Eigen::Vector3d& center, double s, const Eigen::Matrix3d& R,
                             const Eigen::Vector3d& t) {
  Similarity out;
  out.scale = s;
  out.rotation = R;
  out.translation = center + t - s * (R * center);
  return out;
}

Obb transform_obb(const Obb& obb, const Similarity& T) {
  Obb out = obb;
  out.center = T.apply(obb.center);
  out.axes = T.rotation * obb.axes;
  if (T.mirrored()) out.axes.col(2) = -out.axes.col(2);
  out.half_extents = std::abs(T.scale) * obb.half_extents;
  out.variances = T.scale * T.scale * obb.variances;
  return out;
}

void transform_points(Eigen::MatrixXd& V, const Similarity& T) {
  const Eigen::Matrix3d A = T.scale * T.rotation;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d x = V.row(i).transpose();
    V.row(i) = (A * x + T.translation).transpose();
  }
}

Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

bool is_rigid_plus_scale(const Similarity& T) {
  if (!(std::isfinite(T.scale) && T.scale > 0.0) || !T.rotation.array().isFinite().all() ||
      !T.translation.array().isFinite().all())
    return false;
  const double orth = (T.rotation.transpose() * T.rotation - Eigen::Matrix3d::Identity()).norm();
  return orth < 1e-9 && std::abs(T.rotation.determinant() - 1.0) < 1e-9;
}

Similarity similarity_from_matrix(const Eigen::Matrix4d& M, double tolerance) {
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance)
    throw UsageError("'matrix': the bottom row must be 0, 0, 0, 1 (elements 3, 7, 11, 15)");
  const Eigen::Matrix3d A = M.topLeftCorner<3, 3>();
  const double det = A.determinant();
  if (!(det > 0))
    throw UsageError("'matrix': the 3x3 part must be a rotation times a positive scale (det > 0)");
  const double scale = std::cbrt(det);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A / scale, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Similarity T;
  T.scale = scale;
  T.rotation = svd.matrixU() * svd.matrixV().transpose();
  T.translation = M.topRightCorner<3, 1>();
  if ((A / scale - T.rotation).cwiseAbs().maxCoeff() > tolerance)
    throw UsageError("'matrix' is not a similarity (rotation, uniform scale, translation)");
  return T;
}

}  // namespace partsynth
