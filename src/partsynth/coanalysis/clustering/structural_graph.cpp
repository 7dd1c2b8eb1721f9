// Tested by tests/coanalysis/clustering/structural_clustering_test.cpp (through the structural
// clustering).
#include "partsynth/coanalysis/clustering/structural_graph.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/geometry/pca.h"

namespace partsynth {

StructuralGraph build_structural_graph(const Shape& shape, const std::vector<int>& segments,
                                       int num_segments, const Eigen::VectorXd& seg_areas,
                                       const Eigen::MatrixXd& distances,
                                       const StructuralGraphOptions& options) {
  StructuralGraph g;
  g.num_segments = num_segments;
  const auto ns = static_cast<size_t>(num_segments);
  g.adjacent.assign(ns, {});
  g.symmetric.assign(ns, {});
  g.group_of.assign(ns, -1);
  if (num_segments == 0 || shape.num_faces() == 0) return g;

  // Adjacency across shared mesh edges.
  const Eigen::MatrixXi adj = face_adjacency(shape.mesh.F);
  std::vector<std::set<int>> adj_sets(ns);
  for (int f = 0; f < shape.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int h = adj(f, k);
      if (h < 0) continue;
      const int a = segments[static_cast<size_t>(f)], b = segments[static_cast<size_t>(h)];
      if (a != b)
        adj_sets[static_cast<size_t>(a)].insert(b), adj_sets[static_cast<size_t>(b)].insert(a);
    }
  for (size_t a = 0; a < ns; ++a) g.adjacent[a].assign(adj_sets[a].begin(), adj_sets[a].end());

  // Segment centroids (area-weighted face centroids) and the shape's principal planes.
  const Eigen::MatrixXd C = face_centroids(shape.mesh.V, shape.mesh.F);
  const Eigen::VectorXd A = face_areas(shape.mesh.V, shape.mesh.F);
  Eigen::MatrixXd seg_c = Eigen::MatrixXd::Zero(num_segments, 3);
  Eigen::VectorXd seg_w = Eigen::VectorXd::Zero(num_segments);
  for (int f = 0; f < shape.num_faces(); ++f) {
    const int s = segments[static_cast<size_t>(f)];
    const double w = A[f] > 0 ? A[f] : 1e-300;
    seg_c.row(s) += w * C.row(f);
    seg_w[s] += w;
  }
  for (int s = 0; s < num_segments; ++s)
    if (seg_w[s] > 0) seg_c.row(s) /= seg_w[s];
  const Pca3 pca = pca3(shape.mesh.V);
  const double diag = std::max(bounding_box_diagonal(shape.mesh.V), 1e-300);

  std::vector<double> offdiag;
  for (int a = 0; a < num_segments; ++a)
    for (int b = a + 1; b < num_segments; ++b) offdiag.push_back(distances(a, b));
  double median = 0;
  if (!offdiag.empty()) {
    std::nth_element(offdiag.begin(), offdiag.begin() + static_cast<long>(offdiag.size() / 2),
                     offdiag.end());
    median = offdiag[offdiag.size() / 2];
  }
  for (int a = 0; a < num_segments; ++a)
    for (int b = a + 1; b < num_segments; ++b) {
      const double lo = std::min(seg_areas[a], seg_areas[b]),
                   hi = std::max(seg_areas[a], seg_areas[b]);
      if (!(hi > 0) || lo / hi < options.min_area_ratio) continue;
      if (distances(a, b) > options.max_distance_fraction * median) continue;
      bool mirrored = false;
      for (int p = 0; p < 3 && !mirrored; ++p) {
        const Eigen::Vector3d n = pca.axes.col(p);
        const Eigen::Vector3d ca = seg_c.row(a).transpose();
        const Eigen::Vector3d reflected = ca - 2.0 * (ca - pca.mean).dot(n) * n;
        mirrored =
            (reflected - seg_c.row(b).transpose()).norm() <= options.position_tolerance * diag;
      }
      if (mirrored) {
        g.symmetric[static_cast<size_t>(a)].push_back(b);
        g.symmetric[static_cast<size_t>(b)].push_back(a);
      }
    }

  // Level 1: connected components of the symmetry edges with >= 2 members.
  std::vector<int> comp(ns, -1);
  for (int s = 0; s < num_segments; ++s) {
    if (comp[static_cast<size_t>(s)] >= 0 || g.symmetric[static_cast<size_t>(s)].empty()) continue;
    const int id = static_cast<int>(g.groups.size());
    g.groups.emplace_back();
    std::vector<int> stack{s};
    comp[static_cast<size_t>(s)] = id;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      g.groups.back().push_back(u);
      for (int v : g.symmetric[static_cast<size_t>(u)])
        if (comp[static_cast<size_t>(v)] < 0) comp[static_cast<size_t>(v)] = id, stack.push_back(v);
    }
    std::sort(g.groups.back().begin(), g.groups.back().end());
  }
  g.group_of = comp;
  return g;
}

}  // namespace partsynth
