#include "partsynth/explore/obb_for_features.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace partsynth {
namespace {

/// The horizontal unit direction of d, or a fallback from the anchor's axes.
Eigen::Vector3d horizontal_direction(const Eigen::Vector3d& d, const Eigen::Vector3d& up,
                                     const Obb& anchor, double scale, bool& fallback) {
  Eigen::Vector3d h = d - d.dot(up) * up;
  fallback = false;
  if (h.norm() > 1e-12 * std::max(scale, 1e-300)) return h.normalized();
  fallback = true;
  for (int k = 0; k < 3; ++k) {
    h = anchor.axes.col(k) - anchor.axes.col(k).dot(up) * up;
    if (h.norm() > 1e-6) return h.normalized();
  }
  Eigen::Vector3d e = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  return (e - e.dot(up) * up).normalized();
}

}  // namespace

Eigen::Vector4d pair_features(const Obb& moving, const Obb& anchor, bool moving_is_p,
                              const Eigen::Vector3d& contact_normal,
                              const SpatialFeatureOptions& options) {
  return moving_is_p ? spatial_features(moving, anchor, contact_normal, options)
                     : spatial_features(anchor, moving, contact_normal, options);
}

FeatureMove obb_for_features(const Obb& moving, const Obb& anchor, bool moving_is_p,
                             const Eigen::Vector3d& n, const Eigen::Vector3d& contact_center,
                             const Eigen::Vector4d& target_in,
                             const SpatialFeatureOptions& options) {
  FeatureMove out;
  out.obb = moving;
  const double dm = moving.diameter(), da = anchor.diameter();
  if (!(dm > 0.0 && da > 0.0)) {
    out.features = pair_features(moving, anchor, moving_is_p, n, options);
    return out;
  }
  Eigen::Vector4d target = target_in;
  target[1] = std::max(0.0, target[1]);
  target[2] = std::clamp(target[2], 0.0, std::numbers::pi / 2);
  target[3] = std::clamp(target[3], -1.0 + 1e-9, 1.0 - 1e-9);
  const Eigen::Vector4d x0 = pair_features(moving, anchor, moving_is_p, n, options);

  // 1. Scale (eq. 4.9) about the moving box's center.
  double k = 1.0;
  if (target[3] != x0[3]) {
    const double r = relative_scale_from_bounded(target[3], true);  // s'_r(p, q) = d_p / d_q
    const double wanted = moving_is_p ? r * da : da / r;
    k = wanted / dm;
  }
  Obb box = moving;
  box.half_extents *= k;
  box.variances *= k * k;

  // 2. Rotation by Δθ about u_anchor × u_moving through the contact center.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const double dtheta = target[2] - x0[2];
  if (dtheta != 0.0) {
    const Eigen::Vector3d u_a = anchor.best_aligned_direction(n, options.isotropy_tolerance);
    Eigen::Vector3d u_m = box.best_aligned_direction(n, options.isotropy_tolerance);
    if (u_m.dot(u_a) < 0) u_m = -u_m;
    Eigen::Vector3d axis = u_a.cross(u_m);
    if (axis.norm() < 1e-12) {
      out.rotation_skipped = true;
    } else {
      axis.normalize();
      auto theta_of = [&](double phi) {
        Obb b = box;
        b.axes = axis_angle_rotation(axis, phi) * box.axes;
        return axis_angle(b.best_aligned_direction(n, options.isotropy_tolerance), u_a);
      };
      double phi0 = dtheta, f0 = theta_of(phi0) - target[2];
      double best_phi = phi0, best_f = std::abs(f0);
      if (best_f > 1e-13) {
        double phi1 = phi0 - f0, f1 = theta_of(phi1) - target[2];
        for (int it = 0; it < 40 && std::abs(f1) > 1e-13; ++it) {
          if (std::abs(f1) < best_f) best_f = std::abs(f1), best_phi = phi1;
          const double den = f1 - f0;
          const double phi2 = den != 0.0 ? phi1 - f1 * (phi1 - phi0) / den : phi1 - f1;
          phi0 = phi1, f0 = f1;
          phi1 = phi2, f1 = theta_of(phi1) - target[2];
        }
        if (std::abs(f1) < best_f) best_f = std::abs(f1), best_phi = phi1;
      }
      R = axis_angle_rotation(axis, best_phi);
      box.axes = R * box.axes;
      box.center = contact_center + R * (moving.center - contact_center);
    }
  }

  // 3. Translation (eq. 4.8 in world units): solve for the merged diameter D'.
  const Eigen::Vector3d up = options.up.normalized();
  const Eigen::Vector3d d0 = moving_is_p ? Eigen::Vector3d(moving.center - anchor.center)
                                         : Eigen::Vector3d(anchor.center - moving.center);
  const Eigen::Vector3d h =
      horizontal_direction(d0, up, anchor, std::max(dm, da), out.horizontal_fallback);
  if (target[1] == 0.0) out.horizontal_fallback = false;
  const Eigen::Vector3d w = target[0] * up + target[1] * h;
  auto place = [&](double D) {
    box.center = moving_is_p ? Eigen::Vector3d(anchor.center + D * w)
                             : Eigen::Vector3d(anchor.center - D * w);
  };
  auto g = [&](double D) {
    place(D);
    return merged_box_diameter(box, anchor) - D;
  };
  double D0 = merged_box_diameter(box, anchor);
  double g0 = g(D0);
  double D1 = D0 + g0, g1 = g(D1);
  const double tol = 1e-14 * std::max(D0, 1e-300);
  out.converged = false;
  for (int it = 0; it < 80; ++it) {
    if (std::abs(g1) <= tol) {
      out.converged = true;
      break;
    }
    const double den = g1 - g0;
    double D2 = (den != 0.0) ? D1 - g1 * (D1 - D0) / den : D1 + g1;
    if (!(D2 > 0.0) || !std::isfinite(D2)) D2 = D1 + g1;  // fixed-point step
    D0 = D1, g0 = g1;
    D1 = D2, g1 = g(D1);
  }
  place(D1);

  out.obb = box;
  out.transform.scale = k;
  out.transform.rotation = R;
  out.transform.translation = box.center - k * (R * moving.center);
  out.features = pair_features(box, anchor, moving_is_p, n, options);
  return out;
}

}  // namespace partsynth
