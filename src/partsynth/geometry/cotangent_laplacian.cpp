// Tested by tests/coanalysis/features/gaussian_curvature_test.cpp (through the conformal factor).
#include "partsynth/geometry/cotangent_laplacian.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "partsynth/core/mesh_shape.h"

namespace partsynth {

Eigen::SparseMatrix<double> cotangent_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                                const CotangentOptions& options) {
  require_mesh_shape("cotangent_laplacian", V, F);
  const int nv = static_cast<int>(V.rows());
  // Off-diagonal weights accumulated per (i, j), i < j.
  std::vector<Eigen::Triplet<double>> w;
  w.reserve(static_cast<size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int o = F(f, k), i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      if (i == j) continue;
      const Eigen::Vector3d a = V.row(i) - V.row(o), b = V.row(j) - V.row(o);
      const double s = a.cross(b).norm(), c = a.dot(b);
      double cot;
      if (s > 0)
        cot = c / s;
      else
        cot = c > 0 ? options.cot_limit : (c < 0 ? -options.cot_limit : 0.0);
      if (!std::isfinite(cot)) cot = 0;
      cot = std::clamp(cot, -options.cot_limit, options.cot_limit);
      w.emplace_back(std::min(i, j), std::max(i, j), 0.5 * cot);
    }
  }
  Eigen::SparseMatrix<double> W(nv, nv);
  W.setFromTriplets(w.begin(), w.end());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(W.nonZeros()) * 2 + nv);
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(nv);
  for (int col = 0; col < W.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, col); it; ++it) {
      double x = it.value();
      if (options.nonnegative) x = std::max(0.0, x);
      x += options.min_weight;
      const int i = static_cast<int>(it.row()), j = static_cast<int>(it.col());
      t.emplace_back(i, j, -x);
      t.emplace_back(j, i, -x);
      diag[i] += x;
      diag[j] += x;
    }
  for (int i = 0; i < nv; ++i) t.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

}  // namespace partsynth
