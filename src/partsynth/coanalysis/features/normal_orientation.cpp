#include "partsynth/coanalysis/features/normal_orientation.h"

#include <cmath>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

Eigen::VectorXd normal_orientation_feature(const Mesh& mesh, const Eigen::Vector3d& up) {
  const double len = up.norm();
  if (mesh.num_faces() == 0 || !(len > 0)) return Eigen::VectorXd::Zero(mesh.num_faces());
  Eigen::VectorXd f = face_normals(mesh.V, mesh.F) * (up / len);
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (!std::isfinite(f[i])) f[i] = 0;
  return f;
}

}  // namespace partsynth
