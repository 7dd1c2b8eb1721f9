#include "partsynth/graph/spatial_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace partsynth {

const char* feature_name(int feature) {
  static const char* k_names[] = {"d_y", "d_xz", "theta", "s"};
  return feature >= 0 && feature < k_num_features ? k_names[feature] : "?";
}

double bounded_relative_scale(double diam_p, double diam_q, bool p_first) {
  const double s_r = diam_p / diam_q;              // s_r(p, q)
  const double s_o = p_first ? s_r : 1.0 / s_r;    // eq. 4.4
  return s_o > 1.0 ? 1.0 - 1.0 / s_o : s_o - 1.0;  // eq. 4.5
}

double relative_scale_from_bounded(double s, bool p_first) {
  const double s_o = s > 0.0 ? 1.0 / (1.0 - s) : 1.0 + s;  // eq. 4.9
  return p_first ? s_o : 1.0 / s_o;
}

double axis_angle(const Eigen::Vector3d& u_p, const Eigen::Vector3d& u_q) {
  const double c = std::abs(u_p.normalized().dot(u_q.normalized()));
  return std::acos(std::clamp(c, 0.0, 1.0));
}

double merged_box_diameter(const Obb& a, const Obb& b) {
  const Obb& frame = a.diameter() > b.diameter() ? a : b;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Obb* box : {&a, &b})
    for (const Eigen::Vector3d& c : box->corners()) {
      const Eigen::Vector3d l = frame.to_local(c);
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(l);
    }
  return (hi - lo).norm();
}

Eigen::Vector4d spatial_features(const Obb& obb_p, const Obb& obb_q,
                                 const Eigen::Vector3d& contact_normal,
                                 const SpatialFeatureOptions& options) {
  const double merged_diameter = merged_box_diameter(obb_p, obb_q);
  const Eigen::Vector3d up = options.up.normalized();
  const Eigen::Vector3d d = obb_p.center - obb_q.center;
  const double dy = d.dot(up);
  const double dxz = (d - dy * up).norm();
  const Eigen::Vector3d u_p =
      obb_p.best_aligned_direction(contact_normal, options.isotropy_tolerance);
  const Eigen::Vector3d u_q =
      obb_q.best_aligned_direction(contact_normal, options.isotropy_tolerance);
  Eigen::Vector4d x;
  x[0] = merged_diameter > 0 ? dy / merged_diameter : 0.0;
  x[1] = merged_diameter > 0 ? dxz / merged_diameter : 0.0;
  x[2] = axis_angle(u_p, u_q);
  const double dp = obb_p.diameter(), dq = obb_q.diameter();
  x[3] = dp > 0 && dq > 0 ? bounded_relative_scale(dp, dq, true) : 0.0;
  return x;
}

}  // namespace partsynth
