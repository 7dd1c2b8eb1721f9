// Tested by tests/coanalysis/segmentation/ncuts_segmentation_test.cpp (through normalized-cuts
// segmentation).
#include "partsynth/coanalysis/segmentation/affinity_graph.h"

#include <algorithm>
#include <cmath>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

AffinityGraph affinity_graph(const Shape& shape, const DualGraph& dual,
                             const AffinityOptions& options) {
  const int n = dual.num_faces;
  AffinityGraph g;
  g.n = n;
  g.area = n > 0 ? face_areas(shape.mesh.V, shape.mesh.F) : Eigen::VectorXd();
  for (int f = 0; f < n; ++f)
    if (!std::isfinite(g.area[f])) g.area[f] = 0;
  const bool split_components = options.respect_components && shape.components.size() == n;

  // Angular distances and length terms of the kept edges.
  std::vector<char> keep(dual.edges.size(), 1);
  std::vector<double> dist(dual.edges.size(), 0.0);
  double sum_len = 0, sum_dist = 0;
  int kept = 0;
  for (size_t e = 0; e < dual.edges.size(); ++e) {
    const DualEdge& de = dual.edges[e];
    if (split_components && shape.components[de.f0] != shape.components[de.f1]) {
      keep[e] = 0;
      continue;
    }
    const double one_minus_cos = 1.0 - std::cos(de.angle);
    dist[e] = de.concave ? one_minus_cos : options.convex_eta * one_minus_cos;
    if (!std::isfinite(dist[e])) dist[e] = 0;
    const double len = std::isfinite(de.length) ? de.length : 0.0;
    sum_len += len;
    sum_dist += dist[e];
    ++kept;
  }
  const double mean_len = kept > 0 && sum_len > 0 ? sum_len / kept : 1.0;
  const double mean_dist = kept > 0 && sum_dist > 0 ? sum_dist / kept : 1.0;
  const double scale = std::max(options.delta, 1e-12) * mean_dist;

  std::vector<int> count(n + 1, 0);
  for (size_t e = 0; e < dual.edges.size(); ++e)
    if (keep[e]) ++count[dual.edges[e].f0 + 1], ++count[dual.edges[e].f1 + 1];
  g.offset.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) g.offset[i + 1] = g.offset[i] + count[i + 1];
  g.nbr.assign(g.offset[n], 0);
  g.w.assign(g.offset[n], 0.0);
  g.len.assign(g.offset[n], 0.0);
  std::vector<int> fill(g.offset.begin(), g.offset.end() - 1);
  for (size_t e = 0; e < dual.edges.size(); ++e) {
    if (!keep[e]) continue;
    const DualEdge& de = dual.edges[e];
    const double len = std::isfinite(de.length) ? de.length / mean_len : 0.0;
    const double w = std::max(len * std::exp(-dist[e] / scale), options.min_weight);
    g.nbr[fill[de.f0]] = de.f1;
    g.len[fill[de.f0]] = len;
    g.w[fill[de.f0]++] = w;
    g.nbr[fill[de.f1]] = de.f0;
    g.len[fill[de.f1]] = len;
    g.w[fill[de.f1]++] = w;
  }
  // Sum parallel entries (faces sharing two edges) so each row lists a neighbour once.
  std::vector<int> last(n, -1);
  std::vector<int> new_offset(n + 1, 0);
  int out = 0;
  for (int i = 0; i < n; ++i) {
    const int start = out;
    for (int k = g.offset[i]; k < g.offset[i + 1]; ++k) {
      const int j = g.nbr[k];
      if (last[j] >= start) {
        g.w[last[j]] += g.w[k];
        g.len[last[j]] += g.len[k];
      } else {
        last[j] = out;
        g.nbr[out] = j;
        g.w[out] = g.w[k];
        g.len[out] = g.len[k];
        ++out;
      }
    }
    new_offset[i + 1] = out;
  }
  g.nbr.resize(out);
  g.w.resize(out);
  g.len.resize(out);
  g.offset = std::move(new_offset);
  g.degree = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    for (int k = g.offset[i]; k < g.offset[i + 1]; ++k) g.degree[i] += g.w[k];

  // Components of the kept graph.
  g.component = Eigen::VectorXi::Constant(n, -1);
  std::vector<int> stack;
  int c = 0;
  for (int s = 0; s < n; ++s) {
    if (g.component[s] >= 0) continue;
    g.component[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int k = g.offset[f]; k < g.offset[f + 1]; ++k)
        if (g.component[g.nbr[k]] < 0) {
          g.component[g.nbr[k]] = c;
          stack.push_back(g.nbr[k]);
        }
    }
    ++c;
  }
  g.num_components = c;
  return g;
}

}  // namespace partsynth
