// Tested by tests/graph/build_shape_graph_test.cpp (intersecting parts of one label merged).
#include "partsynth/graph/merge_parts.h"

#include <algorithm>
#include <numeric>

#include "partsynth/geometry/obb.h"
#include "partsynth/geometry/obb_overlap.h"
#include "partsynth/graph/contact_candidates.h"

namespace partsynth {

int merge_intersecting_parts(const Mesh& mesh, std::vector<PartNode>& parts,
                             Eigen::VectorXi& part_of_face) {
  const int np = static_cast<int>(parts.size());
  std::vector<int> parent(np);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  int merges = 0;
  for (int a = 0; a < np; ++a)
    for (int b = a + 1; b < np; ++b) {
      if (parts[a].label != parts[b].label || find(a) == find(b)) continue;
      if (!obbs_overlap(parts[a].obb, parts[b].obb)) continue;
      const ContactCandidates cand = contact_candidates(mesh, parts[a], parts[b], 0.0);
      if (!cand.empty() &&
          trees_intersect(cand.tree_a, cand.tree_b, mesh.V, mesh.F, mesh.V, mesh.F)) {
        parent[std::max(find(a), find(b))] = std::min(find(a), find(b));
        ++merges;
      }
    }
  if (merges == 0) return 0;
  std::vector<PartNode> merged;
  std::vector<int> new_index(np, -1);
  for (int i = 0; i < np; ++i) {
    const int r = find(i);
    if (new_index[r] < 0) {
      new_index[r] = static_cast<int>(merged.size());
      merged.push_back(PartNode{parts[i].label, parts[i].component, {}, {}});
    }
    auto& faces = merged[new_index[r]].faces;
    faces.insert(faces.end(), parts[i].faces.begin(), parts[i].faces.end());
  }
  for (size_t i = 0; i < merged.size(); ++i) {
    std::sort(merged[i].faces.begin(), merged[i].faces.end());
    for (int f : merged[i].faces) part_of_face[f] = static_cast<int>(i);
    merged[i].obb = obb_from_faces(mesh.V, mesh.F, merged[i].faces);
  }
  parts = std::move(merged);
  return merges;
}

}  // namespace partsynth
