#include "partsynth/coanalysis/features/gaussian_curvature.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "partsynth/coanalysis/features/geodesic_graph.h"

namespace partsynth {

Eigen::VectorXd vertex_angle_deficits(const Mesh& mesh) {
  const int nv = mesh.num_vertices();
  const Eigen::VectorXi used = referenced_vertices(mesh);
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(nv);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<size_t>(mesh.F.rows()) * 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int o = mesh.F(f, k), i = mesh.F(f, (k + 1) % 3), j = mesh.F(f, (k + 2) % 3);
      const Eigen::Vector3d a = mesh.V.row(i) - mesh.V.row(o), b = mesh.V.row(j) - mesh.V.row(o);
      angle_sum[o] += std::atan2(a.cross(b).norm(), a.dot(b));
      if (o != i) edges.emplace_back(std::min(o, i), std::max(o, i));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<char> boundary(static_cast<size_t>(nv), 0);
  for (size_t e = 0; e < edges.size();) {
    size_t r = e;
    while (r < edges.size() && edges[r] == edges[e]) ++r;
    if (r - e == 1) boundary[edges[e].first] = boundary[edges[e].second] = 1;
    e = r;
  }
  Eigen::VectorXd d = Eigen::VectorXd::Zero(nv);
  for (int v = 0; v < nv; ++v)
    if (used[v]) d[v] = (boundary[v] ? std::numbers::pi : 2 * std::numbers::pi) - angle_sum[v];
  return d;
}

Eigen::VectorXd vertex_gaussian_curvature(const Mesh& mesh) {
  const Eigen::VectorXd d = vertex_angle_deficits(mesh);
  const Eigen::VectorXd a = vertex_areas(mesh);
  Eigen::VectorXd k = Eigen::VectorXd::Zero(d.size());
  for (Eigen::Index v = 0; v < d.size(); ++v)
    if (a[v] > 0) {
      k[v] = d[v] / a[v];
      if (!std::isfinite(k[v])) k[v] = 0;
    }
  return k;
}

Eigen::VectorXd gaussian_curvature_feature(const Mesh& mesh) {
  const Eigen::VectorXd k = vertex_gaussian_curvature(mesh);
  const double total_area = vertex_areas(mesh).sum();
  const double scale = total_area > 0 ? total_area / (4 * std::numbers::pi) : 1.0;
  Eigen::VectorXd f(mesh.num_faces());
  for (Eigen::Index i = 0; i < mesh.F.rows(); ++i) {
    const double x = scale * (k[mesh.F(i, 0)] + k[mesh.F(i, 1)] + k[mesh.F(i, 2)]) / 3.0;
    f[i] = std::isfinite(x) ? std::copysign(std::log1p(std::abs(x)), x) : 0.0;
  }
  return f;
}

}  // namespace partsynth
