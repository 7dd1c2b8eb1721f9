#include "partsynth/synth/align_contacts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace partsynth {
namespace {

/// Contact vectors as columns, reversed when the normal points away from the part.
Eigen::Matrix3d oriented_frame(const Contact& c, const Eigen::Vector3d& part_center) {
  Eigen::Matrix3d F = c.vectors;
  if (F.col(2).dot(part_center - c.center) < 0) F = -F;
  return F;
}

}  // namespace

ContactAlignment align_contacts(const Contact& target, const Eigen::Vector3d& target_part_center,
                                const Contact& donor, const Eigen::Vector3d& donor_part_center,
                                double forced_scale) {
  ContactAlignment out;
  // 1. Scale by the ratio of contact diameters.
  if (forced_scale > 0.0 && std::isfinite(forced_scale)) {
    out.scale = forced_scale;
  } else if (target.diameter > 0 && donor.diameter > 0 &&
             std::isfinite(target.diameter / donor.diameter)) {
    out.scale = target.diameter / donor.diameter;
  } else {
    out.scale_fallback = true;
  }
  // 2. Normals toward the parts.
  const Eigen::Matrix3d Ft = oriented_frame(target, target_part_center);
  Eigen::Matrix3d Fd = oriented_frame(donor, donor_part_center);
  out.target_frame = Ft;
  out.donor_frame = Fd;
  // 3. Mirror across the donor's contact plane when the handedness differs.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  if (Ft.determinant() * Fd.determinant() < 0) {
    const Eigen::Vector3d n = Fd.col(2);
    M -= 2.0 * n * n.transpose();
    Fd = M * Fd;
    out.mirrored = true;
  }
  // 4. Rotate the normals together.
  const Eigen::Vector3d nd = Fd.col(2).normalized(), nt = Ft.col(2).normalized();
  const Eigen::Matrix3d R1 = Eigen::Quaterniond::FromTwoVectors(nd, nt).toRotationMatrix();
  out.normal_rotation = std::acos(std::clamp(nd.dot(nt), -1.0, 1.0));
  // 5. Rotate about the normal: first vectors together (the smaller of the two rotations).
  Eigen::Vector3d v = R1 * Fd.col(0);
  v -= v.dot(nt) * nt;
  Eigen::Vector3d w = Ft.col(0) - Ft.col(0).dot(nt) * nt;
  double phi = 0.0;
  if (v.norm() > 1e-12 && w.norm() > 1e-12) {
    v.normalize();
    w.normalize();
    phi = std::atan2(v.cross(w).dot(nt), v.dot(w));
    if (phi > std::numbers::pi / 2) phi -= std::numbers::pi;
    if (phi < -std::numbers::pi / 2) phi += std::numbers::pi;
  }
  out.first_vector_rotation = phi;
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(phi, nt).toRotationMatrix();
  // 6. Translate the contact centers together.
  out.transform.scale = out.scale;
  out.transform.rotation = R2 * R1 * M;
  out.transform.translation = target.center - out.scale * (out.transform.rotation * donor.center);
  return out;
}

}  // namespace partsynth
