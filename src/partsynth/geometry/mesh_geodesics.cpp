// Tested by tests/coanalysis/features/geodesics_test.cpp (Dijkstra distances on small graphs).
#include "partsynth/geometry/mesh_geodesics.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <utility>

#include "partsynth/core/mesh_shape.h"

namespace partsynth {

VertexGraph mesh_edge_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const std::vector<GraphEdge>& extra) {
  require_mesh_shape("mesh_edge_graph", V, F);
  const int nv = static_cast<int>(V.rows());
  // Undirected edges as (min, max) pairs; sorted and deduplicated.
  std::vector<std::pair<int, int>> e;
  e.reserve(static_cast<size_t>(F.rows()) * 3 + extra.size());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b) e.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  std::vector<GraphEdge> all;
  all.reserve(e.size() + extra.size());
  for (const auto& [a, b] : e) all.push_back({a, b, (V.row(a) - V.row(b)).norm()});
  for (const GraphEdge& x : extra)
    if (x.a != x.b && x.a >= 0 && x.b >= 0 && x.a < nv && x.b < nv)
      all.push_back({x.a, x.b, std::max(0.0, x.length)});

  VertexGraph g;
  g.offsets.assign(static_cast<size_t>(nv) + 1, 0);
  for (const GraphEdge& x : all) ++g.offsets[x.a + 1], ++g.offsets[x.b + 1];
  for (int v = 0; v < nv; ++v) g.offsets[v + 1] += g.offsets[v];
  g.targets.resize(g.offsets.back());
  g.lengths.resize(g.offsets.back());
  std::vector<int> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const GraphEdge& x : all) {
    g.targets[fill[x.a]] = x.b, g.lengths[fill[x.a]++] = x.length;
    g.targets[fill[x.b]] = x.a, g.lengths[fill[x.b]++] = x.length;
  }
  return g;
}

Eigen::VectorXd dijkstra_distances(const VertexGraph& graph, const std::vector<int>& sources) {
  const int nv = graph.num_vertices();
  Eigen::VectorXd d = Eigen::VectorXd::Constant(nv, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int s : sources)
    if (s >= 0 && s < nv && d[s] != 0) d[s] = 0, heap.emplace(0.0, s);
  while (!heap.empty()) {
    const auto [dv, v] = heap.top();
    heap.pop();
    if (dv > d[v]) continue;
    for (int i = graph.offsets[v]; i < graph.offsets[v + 1]; ++i) {
      const int w = graph.targets[i];
      const double nd = dv + graph.lengths[i];
      if (nd < d[w]) d[w] = nd, heap.emplace(nd, w);
    }
  }
  return d;
}

Eigen::VectorXi graph_components(const VertexGraph& graph, int* count) {
  const int nv = graph.num_vertices();
  Eigen::VectorXi c = Eigen::VectorXi::Constant(nv, -1);
  int n = 0;
  std::vector<int> stack;
  for (int s = 0; s < nv; ++s) {
    if (c[s] >= 0) continue;
    c[s] = n;
    stack.push_back(s);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int i = graph.offsets[v]; i < graph.offsets[v + 1]; ++i)
        if (c[graph.targets[i]] < 0) c[graph.targets[i]] = n, stack.push_back(graph.targets[i]);
    }
    ++n;
  }
  if (count) *count = n;
  return c;
}

}  // namespace partsynth
