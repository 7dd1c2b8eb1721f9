#include "partsynth/graph/parts.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace partsynth {

std::vector<Part> find_parts(const Shape& shape, const Eigen::VectorXi* usable,
                             Eigen::VectorXi* part_of_face) {
  const Eigen::MatrixXi& F = shape.mesh.F;
  const int nf = static_cast<int>(F.rows());
  auto label = [&](int f) { return shape.labels.size() == nf ? shape.labels[f] : -1; };
  auto comp = [&](int f) { return shape.components.size() == nf ? shape.components[f] : 0; };
  auto ok = [&](int f) { return usable == nullptr || (*usable)[f] != 0; };

  // Undirected edge keys (min, max) with their face; sorting groups the faces of each edge.
  std::vector<std::pair<uint64_t, int>> edges;
  edges.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    if (!ok(f)) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t a = static_cast<uint32_t>(F(f, k)), b = static_cast<uint32_t>(F(f, (k + 1) % 3));
      if (a > b) std::swap(a, b);
      edges.emplace_back((uint64_t(a) << 32) | b, f);
    }
  }
  std::sort(edges.begin(), edges.end());

  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    // All faces around this edge (more than two on a non-manifold edge) with equal label and
    // component belong together.
    for (size_t a = i; a < j; ++a)
      for (size_t b = a + 1; b < j; ++b) {
        const int fa = edges[a].second, fb = edges[b].second;
        if (label(fa) == label(fb) && comp(fa) == comp(fb)) {
          const int ra = find(fa), rb = find(fb);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    i = j;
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
