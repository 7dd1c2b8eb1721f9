// Tested by tests/explore/part_edits_test.cpp (copy, relabel and delete edits).
#include "partsynth/explore/relabel_part.h"

#include <map>

#include "partsynth/core/error.h"

namespace partsynth {

PartEdit relabel_part(SessionShape& shape, const CollectionContext& ctx, int p, int label) {
  if (p < 0 || p >= shape.num_parts())
    throw UsageError("relabel: part " + std::to_string(p) + " out of range (the shape has " +
                     std::to_string(shape.num_parts()) + " parts)");
  const std::string what = "relabeling part " + part_description(shape, ctx, p);
  if (!shape.part_origin[static_cast<size_t>(p)].copy)
    throw UsageError(what + ": only copied parts can be relabeled (thesis §4.4.2); copy it first");
  if (label < 0 || label >= ctx.labels.size())
    throw PreconditionError(what + ": label " + std::to_string(label) + " out of range");
  PartEdit out;
  const int old_label = shape.graph.parts[static_cast<size_t>(p)].label;
  if (old_label == label) return out;
  const std::vector<int> edges = edges_of_part(shape.graph, p);
  std::map<std::pair<int, int>, int> delta;
  for (int e : edges) {
    const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
    const int other = a.p == p ? a.q : a.p;
    const int lo = shape.graph.parts[static_cast<size_t>(other)].label;
    if (lo == label)
      throw UsageError(what + ": it is adjacent to part " + part_description(shape, ctx, other) +
                       ", which already has that label");
    delta[std::minmax(old_label, lo)] -= 1;
    delta[std::minmax(label, lo)] += 1;
  }
  for (const auto& [labels, d] : delta)
    if (d != 0) check_edge_count(shape, ctx, labels.first, labels.second, d, what, &out.notices);

  shape.graph.parts[static_cast<size_t>(p)].label = label;
  auto geo = std::make_shared<SessionGeometry>(*shape.geometry);
  for (int f : shape.graph.parts[static_cast<size_t>(p)].faces) geo->labels[f] = label;
  shape.geometry = std::move(geo);
  for (int e : edges) {
    const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
    if (shape.graph.parts[static_cast<size_t>(a.p)].label >
        shape.graph.parts[static_cast<size_t>(a.q)].label)
      flip_edge(shape, e);
    reset_edge(shape, ctx, e);
  }
  shape.display_obbs[static_cast<size_t>(p)] = shape.graph.parts[static_cast<size_t>(p)].obb;
  return out;
}

}  // namespace partsynth
