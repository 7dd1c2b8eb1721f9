// Tested by tests/synth/remix_checks_test.cpp (distances of equal and different shapes).
#include "partsynth/synth/remix/shape_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "partsynth/explore/session_parts.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

Eigen::MatrixXd surface_samples(const Mesh& mesh, int count) {
  const Eigen::VectorXd area = face_areas(mesh.V, mesh.F);
  std::vector<double> cumulative(static_cast<size_t>(mesh.num_faces()));
  double total = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) cumulative[static_cast<size_t>(f)] = total += area[f];
  if (!(total > 0) || count < 1) return Eigen::MatrixXd(0, 3);
  Eigen::MatrixXd P(count, 3);
  const double a1 = 0.7548776662466927, a2 = 0.5698402909980532;  // 1/φ₂, 1/φ₂² (plastic number)
  for (int i = 0; i < count; ++i) {
    const double t = (i + 0.5) / count * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), t);
    const int f =
        static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative.begin(), mesh.num_faces() - 1));
    double u = std::fmod(0.5 + a1 * i, 1.0), v = std::fmod(0.5 + a2 * i, 1.0);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Eigen::Vector3d A = mesh.V.row(mesh.F(f, 0)), B = mesh.V.row(mesh.F(f, 1)),
                          C = mesh.V.row(mesh.F(f, 2));
    P.row(i) = (A + u * (B - A) + v * (C - A)).transpose();
  }
  return P;
}

SampledShape sample_shape(const Mesh& mesh, int count) {
  SampledShape s;
  s.tree = std::make_shared<const PointKdTree>(surface_samples(mesh, count));
  s.diagonal = mesh_diagonal(mesh);
  return s;
}

double shape_distance(const SampledShape& a, const SampledShape& b, double stop_at) {
  if (!a.tree || !b.tree || a.tree->size() == 0 || b.tree->size() == 0)
    return std::numeric_limits<double>::infinity();
  const double diag = std::max({a.diagonal, b.diagonal, 1e-300});
  // distance = (sa / na + sb / nb) / (2 diag): the sums only grow, so stop once it reaches stop_at.
  const double na = a.tree->size(), nb = b.tree->size();
  double sa = 0.0, sb = 0.0;
  auto now = [&] { return 0.5 * (sa / na + sb / nb) / diag; };
  for (const auto& [from, to, sum] :
       {std::tuple{a.tree.get(), b.tree.get(), &sa}, std::tuple{b.tree.get(), a.tree.get(), &sb}}) {
    const Eigen::MatrixXd& P = from->points();
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      double d2 = 0.0;
      to->nearest(P.row(i).transpose(), &d2);
      *sum += std::sqrt(d2);
      if ((i & 15) == 15 && now() >= stop_at) return now();
    }
  }
  return now();
}

}  // namespace partsynth
