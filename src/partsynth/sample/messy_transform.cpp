// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <cmath>

#include <Eigen/Geometry>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void transform_shape(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const double log_max = std::log(std::max(1.0, in.scale_max));
  r.scale = std::exp(rng.uniform(-log_max, log_max));
  r.rotation = rng.uniform(-in.rotation_max, in.rotation_max);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(r.rotation, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (Eigen::Vector3d& p : m.V) p = r.scale * (R * p);
  r.counts["transform"] += 1;
}

}  // namespace partsynth::sample
