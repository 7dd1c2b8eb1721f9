#pragma once
/// Detection of faces that break later computations: degenerate (zero-area) and duplicate faces.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct MeshCheck {
  std::vector<int> degenerate_faces;  ///< zero area (repeated index or collinear corners)
  std::vector<int> duplicate_faces;  ///< same vertex set as an earlier face (any order/orientation)
  /// #F mask: 1 where the face is usable (neither degenerate nor a duplicate), else 0.
  Eigen::VectorXi usable;
  bool clean() const { return degenerate_faces.empty() && duplicate_faces.empty(); }
};

/// Find degenerate and duplicate faces. A face is degenerate when its area is below
/// `rel_area_eps` times the squared bounding-box diagonal. Precondition: indices in range.
MeshCheck check_mesh(const Mesh& mesh, double rel_area_eps = 1e-14);

/// Emit one warning per kind of problem found ("FILE: 3 degenerate faces (first: face 17)").
void warn_mesh_check(const std::string& file, const MeshCheck& check);

}  // namespace partsynth
