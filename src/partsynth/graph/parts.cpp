// Tested by tests/graph/build_shape_graph_test.cpp (parts per label and component).
#include "partsynth/graph/parts.h"

#include <algorithm>
#include <numeric>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

std::vector<Part> find_parts(const Shape& shape, const Eigen::VectorXi* usable,
                             Eigen::VectorXi* part_of_face, const Eigen::MatrixXi* adjacency) {
  const Eigen::MatrixXi& F = shape.mesh.F;
  const int nf = static_cast<int>(F.rows());
  auto label = [&](int f) { return shape.labels.size() == nf ? shape.labels[f] : -1; };
  auto comp = [&](int f) { return shape.components.size() == nf ? shape.components[f] : 0; };
  auto ok = [&](int f) { return usable == nullptr || (*usable)[f] != 0; };
  Eigen::MatrixXi own;
  if (adjacency == nullptr && nf > 0) own = face_adjacency(F);
  const Eigen::MatrixXi& adj = adjacency ? *adjacency : own;

  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int f = 0; f < nf; ++f) {
    if (!ok(f)) continue;
    for (int k = 0; k < 3; ++k) {
      const int g = adj(f, k);
      if (g < 0 || !ok(g) || label(f) != label(g) || comp(f) != comp(g)) continue;
      const int ra = find(f), rb = find(g);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }

  std::vector<Part> parts;
  std::vector<int> root_part(nf, -1);
  Eigen::VectorXi pof = Eigen::VectorXi::Constant(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (!ok(f)) continue;
    const int r = find(f);
    if (root_part[r] < 0) {
      root_part[r] = static_cast<int>(parts.size());
      parts.push_back(Part{label(f), comp(f), {}});
    }
    parts[root_part[r]].faces.push_back(f);
    pof[f] = root_part[r];
  }
  if (part_of_face) *part_of_face = std::move(pof);
  return parts;
}

}  // namespace partsynth
