// Tested by tests/graph/graph_invariants_test.cpp (invariants over every sample shape).
#include "partsynth/graph/shape_graph.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <set>

#include "partsynth/graph/graph_options.h"

namespace partsynth {

const char* adjacency_kind_name(AdjacencyKind kind) {
  switch (kind) {
    case AdjacencyKind::shared_edges:
      return "shared_edges";
    case AdjacencyKind::intersection:
      return "intersection";
    case AdjacencyKind::near_gap:
      return "near_gap";
    case AdjacencyKind::user:
      return "user";
  }
  return "?";
}

const char* symmetry_kind_name(SymmetryKind kind) {
  switch (kind) {
    case SymmetryKind::translational:
      return "translational";
    case SymmetryKind::reflective:
      return "reflective";
    case SymmetryKind::rotational:
      return "rotational";
  }
  return "?";
}

std::vector<int> ShapeGraph::labels_present() const {
  std::set<int> s;
  for (const PartNode& p : parts) s.insert(p.label);
  return {s.begin(), s.end()};
}

std::vector<std::pair<int, int>> ShapeGraph::label_adjacency() const {
  std::set<std::pair<int, int>> s;
  for (const AdjacencyEdge& e : adjacency)
    s.insert(std::minmax(parts[e.p].label, parts[e.q].label));
  return {s.begin(), s.end()};
}

std::vector<int> ShapeGraph::symmetric_group(int part) const {
  std::vector<int> group{part};
  std::vector<bool> seen(parts.size(), false);
  seen[part] = true;
  for (size_t i = 0; i < group.size(); ++i)
    for (const SymmetryEdge& s : symmetry) {
      int other = s.a == group[i] ? s.b : (s.b == group[i] ? s.a : -1);
      if (other >= 0 && !seen[other]) {
        seen[other] = true;
        group.push_back(other);
      }
    }
  std::sort(group.begin(), group.end());
  return group;
}

bool ShapeGraph::connected() const {
  if (parts.empty()) return false;
  std::vector<int> parent(parts.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const AdjacencyEdge& e : adjacency) parent[find(e.p)] = find(e.q);
  const int r = find(0);
  for (size_t i = 1; i < parts.size(); ++i)
    if (find(static_cast<int>(i)) != r) return false;
  return true;
}

std::string GraphOptions::cache_key() const {
  char buf[384];
  std::snprintf(buf, sizeof buf,
                "graph-v2 gap=%.17g merge=%d symtol=%.17g symext=%.17g n=%d sym=%d "
                "up=%.17g,%.17g,%.17g upt=%.17g",
                gap_fraction, merge_intersecting_parts ? 1 : 0, symmetry_tolerance,
                symmetry_extent_tolerance, symmetry_samples, detect_symmetry ? 1 : 0, up.x(),
                up.y(), up.z(), symmetry_up_tolerance_degrees);
  return buf;
}

}  // namespace partsynth
