// Tested by tests/param/sample_structure_test.cpp (relations of the sample families).
#include "partsynth/param/collection_analysis.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace partsynth {

GraphOptions AnalysisOptions::graph_options() const {
  GraphOptions g = graph;
  g.up = features.up;
  return g;
}

std::string AnalysisOptions::shape_cache_key() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, " features-v1 up=%.17g,%.17g,%.17g iso=%.17g", features.up.x(),
                features.up.y(), features.up.z(), features.isotropy_tolerance);
  return graph_options().cache_key() + buf;
}

std::vector<Eigen::Vector4d> edge_features(const ShapeGraph& graph,
                                           const SpatialFeatureOptions& options) {
  std::vector<Eigen::Vector4d> out;
  out.reserve(graph.adjacency.size());
  for (const AdjacencyEdge& e : graph.adjacency)
    out.push_back(
        spatial_features(graph.parts[e.p].obb, graph.parts[e.q].obb, e.contact.normal(), options));
  return out;
}

int CollectionAnalysis::find_relation(int a, int b) const {
  if (a > b) std::swap(a, b);
  for (size_t i = 0; i < relations.size(); ++i)
    if (relations[i].label_a == a && relations[i].label_b == b) return static_cast<int>(i);
  return -1;
}

int CollectionAnalysis::relation_edge_index(int relation, int shape, int edge) const {
  const auto& edges = relations[relation].edges;
  for (size_t i = 0; i < edges.size(); ++i)
    if (edges[i].shape == shape && edges[i].edge == edge) return static_cast<int>(i);
  return -1;
}

std::vector<Relation> fit_relations(const std::vector<ShapeGraph>& graphs,
                                    const std::vector<std::vector<Eigen::Vector4d>>& features,
                                    const RelationOptions& options) {
  std::map<std::pair<int, int>, std::vector<RelationEdge>> by_pair;
  for (size_t s = 0; s < graphs.size(); ++s) {
    const ShapeGraph& g = graphs[s];
    for (size_t k = 0; k < g.adjacency.size(); ++k) {
      const AdjacencyEdge& e = g.adjacency[k];
      RelationEdge re;
      re.shape = static_cast<int>(s);
      re.edge = static_cast<int>(k);
      re.part_p = e.p;
      re.part_q = e.q;
      re.x = features[s][k];
      by_pair[{g.parts[e.p].label, g.parts[e.q].label}].push_back(re);
    }
  }
  std::vector<Relation> out;
  for (auto& [pair, edges] : by_pair) {
    std::vector<int> per_shape(graphs.size(), 0);
    for (const RelationEdge& e : edges) per_shape[e.shape] += 1;
    out.push_back(fit_relation(pair.first, pair.second, std::move(edges), per_shape, options));
  }
  return out;
}

}  // namespace partsynth
