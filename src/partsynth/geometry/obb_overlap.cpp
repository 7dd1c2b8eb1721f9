#include "partsynth/geometry/obb_overlap.h"

#include <cmath>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {
constexpr double kParallelEps = 1e-6;
}  // namespace

int obb_separating_axis(const Obb& a, const Obb& b, double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw PreconditionError("obbs_overlap: margin must be finite and >= 0");
  // Everything in a's frame: R = Aᵀ B (b's axes in a's frame), t = Aᵀ (c_b − c_a).
  const Eigen::Matrix3d R = a.axes.transpose() * b.axes;
  const Eigen::Vector3d t = a.axes.transpose() * (b.center - a.center);
  const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + kParallelEps;
  const Eigen::Vector3d ea = a.half_extents.array() + margin;
  const Eigen::Vector3d eb = b.half_extents.array() + margin;

  for (int i = 0; i < 3; ++i) {  // a's face normals
    const double rb = eb[0] * AbsR(i, 0) + eb[1] * AbsR(i, 1) + eb[2] * AbsR(i, 2);
    if (std::abs(t[i]) > ea[i] + rb) return i;
  }
  for (int j = 0; j < 3; ++j) {  // b's face normals
    const double ra = ea[0] * AbsR(0, j) + ea[1] * AbsR(1, j) + ea[2] * AbsR(2, j);
    const double tj = t[0] * R(0, j) + t[1] * R(1, j) + t[2] * R(2, j);
    if (std::abs(tj) > ra + eb[j]) return 3 + j;
  }
  for (int i = 0; i < 3; ++i) {  // edge–edge cross products A_i × B_j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * AbsR(i2, j) + ea[i2] * AbsR(i1, j);
      const double rb = eb[j1] * AbsR(i, j2) + eb[j2] * AbsR(i, j1);
      const double d = t[i2] * R(i1, j) - t[i1] * R(i2, j);
      if (std::abs(d) > ra + rb) return 6 + 3 * i + j;
    }
  }
  return -1;
}

bool obbs_overlap(const Obb& a, const Obb& b, double margin) {
  return obb_separating_axis(a, b, margin) < 0;
}

}  // namespace partsynth
