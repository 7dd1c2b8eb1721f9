#include "partsynth/coanalysis/evaluation/segmentation_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>

#include "partsynth/core/error.h"
#include "partsynth/geometry/dual_graph.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

/// Ids renumbered 0..k-1 (order of first face).
std::vector<int> dense_ids(const std::vector<int>& s, int* k) {
  std::unordered_map<int, int> id;
  std::vector<int> out(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    auto it = id.find(s[i]);
    if (it == id.end()) it = id.emplace(s[i], static_cast<int>(id.size())).first;
    out[i] = it->second;
  }
  *k = static_cast<int>(id.size());
  return out;
}

double c2(double n) { return n * (n - 1) / 2; }

/// Edge-path distance from the vertex set `sources` to every vertex (Dijkstra on mesh edges).
std::vector<double> distances_from(const std::vector<std::vector<std::pair<int, double>>>& adj,
                                   const std::vector<int>& sources) {
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (int s : sources) {
    d[s] = 0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const auto [dist, v] = q.top();
    q.pop();
    if (dist > d[v]) continue;
    for (const auto& [u, len] : adj[v])
      if (dist + len < d[u]) {
        d[u] = dist + len;
        q.push({d[u], u});
      }
  }
  return d;
}

/// Vertices on a cut of segmentation s: endpoints of mesh edges whose faces differ.
std::vector<int> cut_vertices(const DualGraph& g, const std::vector<int>& s, int nv) {
  std::vector<char> on(nv, 0);
  for (const DualEdge& e : g.edges)
    if (s[e.f0] != s[e.f1]) on[e.v0] = on[e.v1] = 1;
  std::vector<int> out;
  for (int v = 0; v < nv; ++v)
    if (on[v]) out.push_back(v);
  return out;
}

/// What every comparison on one mesh shares.
struct MeshContext {
  Eigen::VectorXd area;
  double total_area = 0;
  DualGraph dual;
  std::vector<std::vector<std::pair<int, double>>> adj;  // mesh edges with lengths
  double radius = 0;  // mean distance of the used vertices from their centroid
};

MeshContext mesh_context(const Mesh& mesh) {
  MeshContext c;
  const int nf = mesh.num_faces(), nv = mesh.num_vertices();
  c.area = face_areas(mesh.V, mesh.F);
  for (int f = 0; f < nf; ++f) {
    if (!std::isfinite(c.area[f]) || c.area[f] < 0) c.area[f] = 0;
    c.total_area += c.area[f];
  }
  if (!(c.total_area > 0)) c.area.setOnes(nf), c.total_area = nf;
  c.dual = dual_graph(mesh.V, mesh.F);
  c.adj.resize(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.F(f, k), v = mesh.F(f, (k + 1) % 3);
      if (u == v) continue;
      const double len = (mesh.V.row(u) - mesh.V.row(v)).norm();
      c.adj[u].emplace_back(v, len);  // duplicates (both faces of an edge) are harmless
      c.adj[v].emplace_back(u, len);
    }
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) used[mesh.F(f, k)] = 1;
  Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
  int nused = 0;
  for (int v = 0; v < nv; ++v)
    if (used[v]) centroid += mesh.V.row(v), ++nused;
  centroid /= std::max(nused, 1);
  for (int v = 0; v < nv; ++v)
    if (used[v]) c.radius += (mesh.V.row(v) - centroid).norm();
  c.radius /= std::max(nused, 1);
  return c;
}

void check_lengths(const Mesh& mesh, const std::vector<int>& a_in, const std::vector<int>& b_in) {
  const int nf = mesh.num_faces();
  if (nf < 1) throw PreconditionError("compare_segmentations: the mesh has no faces");
  if (static_cast<int>(a_in.size()) != nf || static_cast<int>(b_in.size()) != nf)
    throw PreconditionError("compare_segmentations: segmentations have " +
                            std::to_string(a_in.size()) + " and " + std::to_string(b_in.size()) +
                            " entries, the mesh has " + std::to_string(nf) + " faces");
}

/// The comparison; `cache_a` holds the distance field of a's cuts once computed.
SegmentationScores compare(const Mesh& mesh, const MeshContext& ctx, const std::vector<int>& a_in,
                           const std::vector<int>& b_in, std::vector<double>* cache_a) {
  const int nf = mesh.num_faces();
  int ka = 0, kb = 0;
  const std::vector<int> a = dense_ids(a_in, &ka), b = dense_ids(b_in, &kb);
  const Eigen::VectorXd& area = ctx.area;
  const double total_area = ctx.total_area;

  // Contingency tables: face counts and areas.
  std::unordered_map<long long, std::pair<double, double>> cell;  // (count, area)
  std::vector<double> na(ka, 0), nb(kb, 0);
  for (int f = 0; f < nf; ++f) {
    auto& c = cell[static_cast<long long>(a[f]) * kb + b[f]];
    c.first += 1;
    c.second += area[f];
    na[a[f]] += 1;
    nb[b[f]] += 1;
  }
  SegmentationScores s;
  // Rand Index error.
  if (nf > 1) {
    double sum = 0;
    for (double x : na) sum += c2(x);
    for (double x : nb) sum += c2(x);
    for (const auto& [key, c] : cell) sum -= 2 * c2(c.first);
    s.rand_index = std::max(0.0, sum / c2(nf));
  }
  // Consistency errors.
  double e12 = 0, e21 = 0, emin = 0;
  for (const auto& [key, c] : cell) {
    const int i = static_cast<int>(key / kb), j = static_cast<int>(key % kb);
    const double d12 = 1 - c.first / na[i], d21 = 1 - c.first / nb[j];
    e12 += c.first * d12;
    e21 += c.first * d21;
    emin += c.first * std::min(d12, d21);
  }
  s.gce = std::max(0.0, std::min(e12, e21) / nf);
  s.lce = std::max(0.0, emin / nf);
  // Hamming distance (area).
  std::vector<double> best_for_a(ka, 0), best_for_b(kb, 0);
  for (const auto& [key, c] : cell) {
    const int i = static_cast<int>(key / kb), j = static_cast<int>(key % kb);
    best_for_a[i] = std::max(best_for_a[i], c.second);
    best_for_b[j] = std::max(best_for_b[j], c.second);
  }
  double matched_b = 0, matched_a = 0;
  for (double x : best_for_b) matched_b += x;
  for (double x : best_for_a) matched_a += x;
  s.hamming_rm = std::clamp((total_area - matched_b) / total_area, 0.0, 1.0);
  s.hamming_rf = std::clamp((total_area - matched_a) / total_area, 0.0, 1.0);
  s.hamming = (s.hamming_rm + s.hamming_rf) / 2;

  // Cut discrepancy.
  const int nv = mesh.num_vertices();
  const DualGraph& g = ctx.dual;
  const std::vector<int> cut_a = cut_vertices(g, a, nv), cut_b = cut_vertices(g, b, nv);
  if (cut_a.empty() && cut_b.empty()) {
    s.cut_discrepancy = 0;
  } else if (cut_a.empty() || cut_b.empty()) {
    s.cut_discrepancy = 0;
    s.cut_discrepancy_defined = false;
  } else {
    std::vector<double> local_a;
    std::vector<double>& to_a = cache_a ? *cache_a : local_a;
    if (to_a.empty()) to_a = distances_from(ctx.adj, cut_a);
    const std::vector<double> to_b = distances_from(ctx.adj, cut_b);
    double sum = 0;
    long count = 0;
    for (int v : cut_a)
      if (std::isfinite(to_b[v])) sum += to_b[v], ++count;
    for (int v : cut_b)
      if (std::isfinite(to_a[v])) sum += to_a[v], ++count;
    const double radius = ctx.radius;
    if (count == 0 || !(radius > 0)) {
      s.cut_discrepancy_defined = count > 0;
      s.cut_discrepancy = 0;
    } else {
      s.cut_discrepancy = sum / count / radius;
    }
  }
  return s;
}

}  // namespace

SegmentationScores compare_segmentations(const Mesh& mesh, const std::vector<int>& a,
                                         const std::vector<int>& b) {
  check_lengths(mesh, a, b);
  return compare(mesh, mesh_context(mesh), a, b, nullptr);
}

SegmentationScores mean_scores(const std::vector<SegmentationScores>& scores) {
  SegmentationScores m;
  if (scores.empty()) return m;
  int cd = 0;
  for (const SegmentationScores& s : scores) {
    m.rand_index += s.rand_index;
    m.hamming += s.hamming;
    m.hamming_rm += s.hamming_rm;
    m.hamming_rf += s.hamming_rf;
    m.gce += s.gce;
    m.lce += s.lce;
    if (s.cut_discrepancy_defined) m.cut_discrepancy += s.cut_discrepancy, ++cd;
  }
  const double n = static_cast<double>(scores.size());
  m.rand_index /= n;
  m.hamming /= n;
  m.hamming_rm /= n;
  m.hamming_rf /= n;
  m.gce /= n;
  m.lce /= n;
  m.cut_discrepancy_defined = cd > 0;
  m.cut_discrepancy = cd > 0 ? m.cut_discrepancy / cd : 0.0;
  return m;
}

SegmentationScores average_scores(const Mesh& mesh, const std::vector<int>& predicted,
                                  const std::vector<std::vector<int>>& humans) {
  if (humans.empty()) throw PreconditionError("average_scores: no reference segmentations");
  for (const auto& h : humans) check_lengths(mesh, predicted, h);
  const MeshContext ctx = mesh_context(mesh);
  std::vector<double> cache;
  std::vector<SegmentationScores> all;
  all.reserve(humans.size());
  for (const auto& h : humans) all.push_back(compare(mesh, ctx, predicted, h, &cache));
  return mean_scores(all);
}

}  // namespace partsynth
