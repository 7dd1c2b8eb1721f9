// Tested by tests/coanalysis/features/geodesics_test.cpp (the bridged graph's distances).
#include "partsynth/coanalysis/preparation/bridge_components.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <tuple>

#include "partsynth/geometry/point_kd_tree.h"

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(static_cast<size_t>(n)) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    p[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

}  // namespace

std::vector<GraphEdge> bridge_components(const Mesh& mesh, BridgeStats* stats) {
  BridgeStats st;
  std::vector<GraphEdge> extra;
  const VertexGraph g = mesh_edge_graph(mesh.V, mesh.F);
  std::vector<char> used(static_cast<size_t>(mesh.num_vertices()), 0);
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) used[static_cast<size_t>(mesh.F.data()[i])] = 1;
  int ncomp = 0;
  const Eigen::VectorXi comp = graph_components(g, &ncomp);
  std::vector<int> ids;  // referenced vertices
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (used[static_cast<size_t>(v)]) ids.push_back(v);
  {
    std::vector<int> cs;
    for (int v : ids) cs.push_back(comp[v]);
    std::sort(cs.begin(), cs.end());
    st.components = static_cast<int>(std::unique(cs.begin(), cs.end()) - cs.begin());
  }
  if (st.components <= 1) {
    if (stats) *stats = st;
    return extra;
  }
  const int n = static_cast<int>(ids.size());
  Eigen::MatrixXd P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) = mesh.V.row(ids[i]);
  const double weld = 1e-6 * bounding_box_diagonal(P);

  UnionFind uf(ncomp);
  {
    const PointKdTree tree(P);
    const int k = std::min(16, n);
    std::vector<std::tuple<double, int, int>> cand;  // (length, i, j) over ids indices
    std::vector<int> idx(static_cast<size_t>(k));
    std::vector<double> d2(static_cast<size_t>(k));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d q = P.row(i);
      const int found = tree.nearest(q, k, idx.data(), d2.data());
      for (size_t r = 0; r < static_cast<size_t>(found); ++r) {
        const int j = static_cast<int>(idx[r]);
        if (j <= i || comp[ids[i]] == comp[ids[j]]) continue;
        const double len = std::sqrt(std::max(0.0, d2[r]));
        if (len <= weld) extra.push_back({ids[i], ids[j], len}), ++st.touching;
        cand.emplace_back(len, i, j);
      }
    }
    std::sort(cand.begin(), cand.end());
    for (const auto& [len, i, j] : cand)
      if (uf.unite(comp[ids[i]], comp[ids[j]])) {
        ++st.bridges;
        st.largest = std::max(st.largest, len);
        if (len > weld) extra.push_back({ids[i], ids[j], len});
      }
  }
  // Groups still apart: join each to the largest group by its closest vertex pair.
  std::vector<int> group(static_cast<size_t>(n));
  std::vector<int> size(static_cast<size_t>(ncomp), 0);
  for (int i = 0; i < n; ++i) group[i] = uf.find(comp[ids[i]]), ++size[group[i]];
  const int main = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  if (std::count_if(size.begin(), size.end(), [](int s) { return s > 0; }) > 1) {
    std::vector<int> in_main;
    for (int i = 0; i < n; ++i)
      if (group[i] == main) in_main.push_back(i);
    Eigen::MatrixXd M(static_cast<Eigen::Index>(in_main.size()), 3);
    for (size_t r = 0; r < in_main.size(); ++r)
      M.row(static_cast<Eigen::Index>(r)) = P.row(in_main[r]);
    const PointKdTree tree(M);
    std::vector<std::tuple<double, int, int>> best(
        static_cast<size_t>(ncomp), {std::numeric_limits<double>::infinity(), -1, -1});
    for (int i = 0; i < n; ++i) {
      if (group[i] == main) continue;
      double d2 = 0;
      const Eigen::Vector3d q = P.row(i);
      const int idx = tree.nearest(q, &d2);
      const double len = std::sqrt(std::max(0.0, d2));
      if (len < std::get<0>(best[group[i]])) best[group[i]] = {len, i, in_main[idx]};
    }
    for (const auto& [len, i, j] : best)
      if (i >= 0) {
        extra.push_back({ids[i], ids[j], len});
        ++st.bridges;
        st.largest = std::max(st.largest, len);
      }
  }
  if (stats) *stats = st;
  return extra;
}

}  // namespace partsynth
