// Tested by tests/explore/part_edits_test.cpp (copy, relabel and delete edits).
#include "partsynth/explore/delete_edge.h"

#include <map>

#include "partsynth/core/error.h"
#include "partsynth/explore/edit_parameters.h"

namespace partsynth {
namespace {

/// Remove the edges `edges` (ascending) from the graph and the per-edge data.
void erase_edges(SessionShape& shape, const std::vector<int>& edges) {
  for (auto it = edges.rbegin(); it != edges.rend(); ++it) {
    const auto k = static_cast<std::ptrdiff_t>(*it);
    shape.graph.adjacency.erase(shape.graph.adjacency.begin() + k);
    shape.edge_relation.erase(shape.edge_relation.begin() + k);
    shape.base_features.erase(shape.base_features.begin() + k);
    shape.base_parameters.erase(shape.base_parameters.begin() + k);
    shape.parameters.erase(shape.parameters.begin() + k);
    shape.features.erase(shape.features.begin() + k);
  }
}

}  // namespace

PartEdit delete_edge(SessionShape& shape, const CollectionContext& ctx, const EdgeSelection& sel) {
  check_selection(shape, sel);
  const AdjacencyEdge a = shape.graph.adjacency[static_cast<size_t>(sel.edge)];
  const std::string what = "deleting edge " + part_description(shape, ctx, a.p) + " - " +
                           part_description(shape, ctx, a.q);
  PartEdit out;
  check_edge_count(shape, ctx, shape.graph.parts[static_cast<size_t>(a.p)].label,
                   shape.graph.parts[static_cast<size_t>(a.q)].label, -1, what, &out.notices);
  SessionShape next = shape;
  erase_edges(next, {sel.edge});
  out.removed_edges = 1;
  std::vector<int> isolated;
  for (int p : {a.p, a.q})
    if (edges_of_part(next.graph, p).empty()) isolated.push_back(p);
  if (static_cast<int>(isolated.size()) == next.num_parts())
    throw UsageError(what + ": that would remove every part of the shape");
  if (!isolated.empty()) {
    remove_parts(next, isolated);
    out.removed_parts = isolated;
    for (int p : isolated)
      out.notices.push_back("part " + part_description(shape, ctx, p) +
                            " has no adjacency edge left and was removed");
  }
  shape = std::move(next);
  return out;
}

PartEdit delete_part(SessionShape& shape, const CollectionContext& ctx, int part) {
  if (part < 0 || part >= shape.num_parts())
    throw UsageError("delete part: part " + std::to_string(part) + " out of range (the shape has " +
                     std::to_string(shape.num_parts()) + " parts)");
  if (shape.num_parts() == 1) throw UsageError("delete part: the shape has no other part");
  const std::string what = "deleting part " + part_description(shape, ctx, part);
  PartEdit out;
  std::map<std::pair<int, int>, int> per_relation;
  const std::vector<int> edges = edges_of_part(shape.graph, part);
  for (int e : edges) {
    const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
    per_relation[{shape.graph.parts[static_cast<size_t>(a.p)].label,
                  shape.graph.parts[static_cast<size_t>(a.q)].label}] -= 1;
  }
  for (const auto& [labels, delta] : per_relation)
    check_edge_count(shape, ctx, labels.first, labels.second, delta, what, &out.notices);
  remove_parts(shape, {part});
  out.removed_parts = {part};
  out.removed_edges = static_cast<int>(edges.size());
  return out;
}

}  // namespace partsynth
