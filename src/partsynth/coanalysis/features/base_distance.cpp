#include "partsynth/coanalysis/features/base_distance.h"

#include <cmath>
#include <limits>
#include <vector>

#include "partsynth/coanalysis/features/geodesic_graph.h"

namespace partsynth {

Eigen::VectorXd base_distance_feature(const Mesh& mesh, const VertexGraph& graph,
                                      const Eigen::Vector3d& up, double height_fraction) {
  const int nf = mesh.num_faces();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(nf);
  const double len = up.norm();
  if (nf == 0 || !(len > 0)) return f;
  const Eigen::VectorXi used = referenced_vertices(mesh);
  const Eigen::VectorXd h = mesh.V * (up / len);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index v = 0; v < h.size(); ++v)
    if (used[v]) lo = std::min(lo, h[v]), hi = std::max(hi, h[v]);
  const double limit = lo + std::max(0.0, height_fraction) * (hi - lo);
  std::vector<int> sources;
  for (Eigen::Index v = 0; v < h.size(); ++v)
    if (used[v] && h[v] <= limit) sources.push_back(static_cast<int>(v));
  const Eigen::VectorXd d = dijkstra_distances(graph, sources);
  for (int i = 0; i < nf; ++i) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = d[mesh.F(i, k)];
      s += std::isfinite(x) ? x : 0.0;
    }
    f[i] = s / 3.0;
  }
  const double m = f.maxCoeff();
  if (m > 0 && std::isfinite(m)) f /= m;
  return f;
}

}  // namespace partsynth
