// Tested by tests/explore/part_edits_test.cpp (edge references, parts and geometry of session
// shapes).
#include "partsynth/explore/session_shape.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"

namespace partsynth {

int moving_part(const ShapeGraph& graph, const EdgeSelection& s) {
  const AdjacencyEdge& e = graph.adjacency.at(static_cast<size_t>(s.edge));
  return s.reversed ? e.q : e.p;
}

int anchor_part(const ShapeGraph& graph, const EdgeSelection& s) {
  const AdjacencyEdge& e = graph.adjacency.at(static_cast<size_t>(s.edge));
  return s.reversed ? e.p : e.q;
}

void reset_edge(SessionShape& shape, const CollectionContext& ctx, int e) {
  const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
  const size_t k = static_cast<size_t>(e);
  if (shape.edge_relation.size() < shape.graph.adjacency.size()) {
    const size_t n = shape.graph.adjacency.size();
    shape.edge_relation.resize(n, -1);
    shape.base_features.resize(n, Eigen::Vector4d::Zero());
    shape.base_parameters.resize(n);
    shape.parameters.resize(n);
    shape.features.resize(n, Eigen::Vector4d::Zero());
  }
  const int r =
      ctx.analysis.find_relation(shape.graph.parts[a.p].label, shape.graph.parts[a.q].label);
  shape.edge_relation[k] = r;
  shape.base_features[k] = spatial_features(shape.graph.parts[a.p].obb, shape.graph.parts[a.q].obb,
                                            a.contact.normal(), ctx.features);
  shape.base_parameters[k] =
      r >= 0 ? ctx.analysis.relations[r].project(shape.base_features[k]) : Eigen::VectorXd();
  shape.parameters[k] = shape.base_parameters[k];
  shape.features[k] = shape.base_features[k];
}

SessionShape session_shape_from_collection(const CollectionContext& ctx, int i) {
  if (i < 0 || i >= ctx.num_shapes())
    throw UsageError("shape index " + std::to_string(i) + " out of range (the collection has " +
                     std::to_string(ctx.num_shapes()) + " shapes)");
  const Shape& src = ctx.shapes[static_cast<size_t>(i)];
  auto geo = std::make_shared<SessionGeometry>();
  geo->mesh = src.mesh;
  geo->part_of_face = ctx.part_of_face[static_cast<size_t>(i)];
  geo->labels = src.labels.size() == src.num_faces()
                    ? src.labels
                    : Eigen::VectorXi::Constant(src.num_faces(), -1);
  geo->provenance.resize(static_cast<size_t>(src.num_faces()));
  for (int f = 0; f < src.num_faces(); ++f)
    geo->provenance[static_cast<size_t>(f)] = {i, geo->part_of_face[f], f};

  SessionShape s;
  s.name = src.name;
  s.origin_shape = i;
  s.graph = ctx.analysis.graphs[static_cast<size_t>(i)];
  for (size_t p = 0; p < s.graph.parts.size(); ++p)
    for (int f : s.graph.parts[p].faces) geo->labels[f] = s.graph.parts[p].label;
  s.geometry = std::move(geo);
  s.part_origin.resize(s.graph.parts.size());
  for (size_t p = 0; p < s.graph.parts.size(); ++p) s.part_origin[p] = {i, static_cast<int>(p)};
  const size_t ne = s.graph.adjacency.size();
  s.edge_relation.assign(ne, -1);
  s.base_features.resize(ne);
  s.base_parameters.resize(ne);
  s.features.resize(ne);
  const auto& stored = ctx.analysis.features[static_cast<size_t>(i)];
  for (size_t e = 0; e < ne; ++e) {
    const AdjacencyEdge& a = s.graph.adjacency[e];
    const int r = ctx.analysis.find_relation(s.graph.parts[a.p].label, s.graph.parts[a.q].label);
    s.edge_relation[e] = r;
    s.base_features[e] = e < stored.size()
                             ? stored[e]
                             : spatial_features(s.graph.parts[a.p].obb, s.graph.parts[a.q].obb,
                                                a.contact.normal(), ctx.features);
    s.base_parameters[e] =
        r >= 0 ? ctx.analysis.relations[r].project(s.base_features[e]) : Eigen::VectorXd();
    s.features[e] = s.base_features[e];
  }
  s.parameters = s.base_parameters;
  s.display_obbs.reserve(s.graph.parts.size());
  for (const PartNode& p : s.graph.parts) s.display_obbs.push_back(p.obb);
  return s;
}

int find_edge(const ShapeGraph& graph, int a, int b) {
  for (size_t e = 0; e < graph.adjacency.size(); ++e) {
    const AdjacencyEdge& x = graph.adjacency[e];
    if ((x.p == a && x.q == b) || (x.p == b && x.q == a)) return static_cast<int>(e);
  }
  return -1;
}

std::vector<int> edges_of_part(const ShapeGraph& graph, int p) {
  std::vector<int> out;
  for (size_t e = 0; e < graph.adjacency.size(); ++e)
    if (graph.adjacency[e].p == p || graph.adjacency[e].q == p) out.push_back(static_cast<int>(e));
  return out;
}

int count_edges(const SessionShape& shape, int a, int b) {
  if (a > b) std::swap(a, b);
  int n = 0;
  for (const AdjacencyEdge& e : shape.graph.adjacency) {
    const auto [x, y] = std::minmax(shape.graph.parts[e.p].label, shape.graph.parts[e.q].label);
    n += (x == a && y == b);
  }
  return n;
}

std::vector<RelationTally> session_tallies(const SessionShape& shape,
                                           const CollectionContext& ctx) {
  std::vector<RelationTally> t(ctx.analysis.relations.size());
  for (size_t r = 0; r < t.size(); ++r)
    t[r].sum = Eigen::VectorXd::Zero(ctx.analysis.relations[r].num_params);
  for (size_t e = 0; e < shape.graph.adjacency.size(); ++e) {
    const int r = shape.edge_relation[e];
    if (r < 0) continue;
    t[static_cast<size_t>(r)].count += 1;
    if (shape.parameters[e].size() == t[static_cast<size_t>(r)].sum.size())
      t[static_cast<size_t>(r)].sum += shape.parameters[e];
  }
  return t;
}

EdgeSelection select_edge(const SessionShape& shape, int p, int q) {
  const int n = shape.num_parts();
  if (p < 0 || p >= n || q < 0 || q >= n)
    throw UsageError("edge " + std::to_string(p) + ":" + std::to_string(q) +
                     ": part index out of range (the shape has " + std::to_string(n) + " parts)");
  const int e = find_edge(shape.graph, p, q);
  if (e < 0)
    throw UsageError("parts " + std::to_string(p) + " and " + std::to_string(q) +
                     " are not adjacent (no adjacency edge between them)");
  return {e, shape.graph.adjacency[static_cast<size_t>(e)].p != p};
}

std::vector<int> resolve_parts(const SessionShape& shape, const CollectionContext& ctx,
                               const std::string& ref) {
  if (!ref.empty() &&
      std::all_of(ref.begin(), ref.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const std::optional<long> v = to_int<long>(ref);  // nullopt: too large for a long
    if (!v || *v >= shape.num_parts())
      throw UsageError("part " + ref + " out of range (the shape has " +
                       std::to_string(shape.num_parts()) + " parts)");
    return {static_cast<int>(*v)};
  }
  const int label = ctx.label_index(ref);
  std::vector<int> out;
  for (int p = 0; p < shape.num_parts(); ++p)
    if (shape.graph.parts[static_cast<size_t>(p)].label == label) out.push_back(p);
  if (out.empty()) throw UsageError("the shape has no part labeled '" + ref + "'");
  return out;
}

EdgeSelection select_edge(const SessionShape& shape, const CollectionContext& ctx,
                          const std::string& a, const std::string& b) {
  const std::vector<int> P = resolve_parts(shape, ctx, a), Q = resolve_parts(shape, ctx, b);
  std::vector<std::pair<int, int>> pairs;
  for (int p : P)
    for (int q : Q)
      if (p != q && find_edge(shape.graph, p, q) >= 0) pairs.emplace_back(p, q);
  if (pairs.empty())
    throw UsageError("edge " + a + ":" + b + ": the parts are not adjacent (no adjacency edge)");
  if (pairs.size() > 1) {
    const std::vector<int> gp = shape.graph.symmetric_group(pairs[0].first);
    const std::vector<int> gq = shape.graph.symmetric_group(pairs[0].second);
    for (const auto& [p, q] : pairs)
      if (!std::binary_search(gp.begin(), gp.end(), p) ||
          !std::binary_search(gq.begin(), gq.end(), q)) {
        std::string list;
        for (const auto& [x, y] : pairs) {
          list += ' ';
          list += std::to_string(x);
          list += ':';
          list += std::to_string(y);
        }
        throw UsageError("edge " + a + ":" + b + " is ambiguous (part pairs" + list +
                         " are not symmetric to each other); give part indices");
      }
    std::sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) {
      return find_edge(shape.graph, x.first, x.second) < find_edge(shape.graph, y.first, y.second);
    });
  }
  return select_edge(shape, pairs[0].first, pairs[0].second);
}

std::string part_description(const SessionShape& shape, const CollectionContext& ctx, int p) {
  const int l = shape.graph.parts.at(static_cast<size_t>(p)).label;
  return std::to_string(p) + " (" + (l >= 0 && l < ctx.labels.size() ? ctx.labels.names[l] : "?") +
         ")";
}

}  // namespace partsynth
