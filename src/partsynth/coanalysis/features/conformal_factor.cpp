// Tested by tests/coanalysis/features/gaussian_curvature_test.cpp (the conformal factor beside the
// curvature it integrates).
#include "partsynth/coanalysis/features/conformal_factor.h"

#include <cmath>
#include <vector>

#include <Eigen/SparseCholesky>

#include "partsynth/coanalysis/features/gaussian_curvature.h"
#include "partsynth/coanalysis/features/geodesic_graph.h"
#include "partsynth/geometry/cotangent_laplacian.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

ConformalFactorResult vertex_conformal_factor(const Mesh& mesh) {
  ConformalFactorResult r;
  const int nv = mesh.num_vertices();
  CotangentOptions co;
  co.nonnegative = true;
  co.min_weight = 1e-8;
  r.L = cotangent_laplacian(mesh.V, mesh.F, co);
  const Eigen::VectorXd ko = vertex_angle_deficits(mesh);
  const Eigen::VectorXd area = vertex_areas(mesh);
  const Eigen::VectorXi used = referenced_vertices(mesh);
  int ncomp = 0;
  const Eigen::VectorXi comp = graph_components(mesh_edge_graph(mesh.V, mesh.F), &ncomp);
  Eigen::VectorXd ksum = Eigen::VectorXd::Zero(ncomp), asum = Eigen::VectorXd::Zero(ncomp),
                  nsum = Eigen::VectorXd::Zero(ncomp);
  std::vector<int> pin(static_cast<size_t>(ncomp), -1);
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ksum[comp[v]] += ko[v], asum[comp[v]] += area[v], nsum[comp[v]] += 1;
    if (pin[comp[v]] < 0) pin[comp[v]] = v;
  }
  r.rhs = Eigen::VectorXd::Zero(nv);
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const int c = comp[v];
    const double share = asum[c] > 0 ? area[v] / asum[c] : 1.0 / nsum[c];
    r.rhs[v] = ksum[c] * share - ko[v];
  }
  // Pinned system: rows/columns of pinned and unused vertices replaced by the identity.
  std::vector<char> fixed(static_cast<size_t>(nv), 0);
  for (int v = 0; v < nv; ++v) fixed[v] = !used[v];
  for (int p : pin)
    if (p >= 0) fixed[p] = 1;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(r.L.nonZeros()) + nv);
  for (int col = 0; col < r.L.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(r.L, col); it; ++it)
      if (!fixed[it.row()] && !fixed[it.col()]) t.emplace_back(it.row(), it.col(), it.value());
  Eigen::VectorXd b = r.rhs;
  for (int v = 0; v < nv; ++v)
    if (fixed[v]) t.emplace_back(v, v, 1.0), b[v] = 0;
  Eigen::SparseMatrix<double> A(nv, nv);
  A.setFromTriplets(t.begin(), t.end());
  r.phi = Eigen::VectorXd::Zero(nv);
  if (nv > 0) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() == Eigen::Success) r.phi = solver.solve(b);
    if (solver.info() != Eigen::Success || !r.phi.array().isFinite().all()) {
      r.phi.setZero();
      r.solved = false;
    }
  }
  // Zero area-weighted mean per component.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(ncomp);
  for (int v = 0; v < nv; ++v)
    if (used[v])
      mean[comp[v]] +=
          r.phi[v] * (asum[comp[v]] > 0 ? area[v] / asum[comp[v]] : 1.0 / nsum[comp[v]]);
  for (int v = 0; v < nv; ++v) r.phi[v] = used[v] ? r.phi[v] - mean[comp[v]] : 0.0;
  return r;
}

Eigen::VectorXd conformal_factor_feature(const Mesh& mesh) {
  const Eigen::VectorXd phi = vertex_conformal_factor(mesh).phi;
  Eigen::VectorXd f(mesh.num_faces());
  for (Eigen::Index i = 0; i < mesh.F.rows(); ++i) {
    const double x = (phi[mesh.F(i, 0)] + phi[mesh.F(i, 1)] + phi[mesh.F(i, 2)]) / 3.0;
    f[i] = std::isfinite(x) ? x : 0.0;
  }
  return f;
}

}  // namespace partsynth
