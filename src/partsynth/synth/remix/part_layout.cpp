// Tested by tests/synth/remix_checks_test.cpp (through the checks that use it).
#include "partsynth/synth/remix/part_layout.h"

#include <algorithm>

#include "partsynth/explore/session_parts.h"

namespace partsynth {

std::vector<int> PartLayout::part_vertices(int p) const {
  std::vector<int> v;
  for (int f : part_faces[static_cast<size_t>(p)])
    for (int k = 0; k < 3; ++k) v.push_back(mesh.F(f, k));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

bool PartLayout::adjacent(int a, int b) const {
  const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
  return std::find(adjacency.begin(), adjacency.end(), key) != adjacency.end();
}

PartLayout part_layout(const SessionShape& shape) {
  PartLayout L;
  L.mesh = shape.mesh();
  for (const PartNode& p : shape.graph.parts) {
    L.part_faces.push_back(p.faces);
    L.part_labels.push_back(p.label);
    L.trees.push_back(ObbTree::build(L.mesh.V, L.mesh.F, p.faces));
  }
  auto add = [](std::vector<std::pair<int, int>>& v, int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    if (std::find(v.begin(), v.end(), key) == v.end()) v.push_back(key);
  };
  for (const AdjacencyEdge& e : shape.graph.adjacency) add(L.adjacency, e.p, e.q);
  for (const SymmetryEdge& s : shape.graph.symmetry) add(L.symmetry, s.a, s.b);
  std::sort(L.adjacency.begin(), L.adjacency.end());
  std::sort(L.symmetry.begin(), L.symmetry.end());
  L.diagonal = mesh_diagonal(L.mesh);
  return L;
}

}  // namespace partsynth
