#include "partsynth/geometry/sub_mesh.h"

#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

Mesh sub_mesh(const Mesh& mesh, const std::vector<int>& faces) {
  std::vector<int> id(static_cast<size_t>(mesh.num_vertices()), -1);  // mesh vertex → new index
  std::vector<int> used;                                              // new index → mesh vertex
  Mesh out;
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) {
    const int f = faces[i];
    if (f < 0 || f >= mesh.num_faces())
      throw PreconditionError("sub_mesh: face index " + std::to_string(f) + " out of range [0, " +
                              std::to_string(mesh.num_faces()) + ")");
    for (int k = 0; k < 3; ++k) {
      int& v = id[static_cast<size_t>(mesh.F(f, k))];
      if (v < 0) {
        v = static_cast<int>(used.size());
        used.push_back(mesh.F(f, k));
      }
      out.F(static_cast<Eigen::Index>(i), k) = v;
    }
  }
  out.V.resize(static_cast<Eigen::Index>(used.size()), 3);
  for (size_t i = 0; i < used.size(); ++i)
    out.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(used[i]);
  return out;
}

}  // namespace partsynth
