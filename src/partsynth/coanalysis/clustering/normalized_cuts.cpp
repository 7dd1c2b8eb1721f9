#include "partsynth/coanalysis/clustering/normalized_cuts.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "partsynth/core/error.h"

namespace partsynth {

NormalizedCutsResult normalized_cuts(const Eigen::MatrixXd& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n) throw UsageError("normalized cuts: affinity matrix is not square");
  if (n == 0) throw UsageError("normalized cuts: no segments to cluster");
  if (!auto_k && k < 1) throw UsageError("normalized cuts: the number of clusters must be >= 1");
  if (!auto_k && k > n)
    throw UsageError("cannot make " + std::to_string(k) + " clusters from " + std::to_string(n) +
                     " segments (ask for fewer clusters or more segments)");
  const Eigen::VectorXd deg = A.rowwise().sum();
  Eigen::VectorXd inv_sqrt(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_sqrt[i] = deg[i] > 0 ? 1.0 / std::sqrt(deg[i]) : 0.0;
  Eigen::MatrixXd L = -(inv_sqrt.asDiagonal() * A * inv_sqrt.asDiagonal());
  L.diagonal().array() += 1.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(L);
  if (eig.info() != Eigen::Success) throw Error("normalized cuts: eigen decomposition failed");
  NormalizedCutsResult r;
  r.eigenvalues = eig.eigenvalues();
  if (auto_k) {
    const int kmax = static_cast<int>(std::min<Eigen::Index>(n, options.max_auto_clusters));
    k = std::min<int>(static_cast<int>(n), 2);
    double best_gap = -1;
    for (int c = 2; c <= kmax; ++c) {
      const double next = c < n ? r.eigenvalues[c] : 2.0;
      const double gap = next - r.eigenvalues[c - 1];
      if (gap > best_gap) best_gap = gap, k = c;
    }
    if (n == 1) k = 1;
  }
  Eigen::MatrixXd U = eig.eigenvectors().leftCols(k);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double len = U.row(i).norm();
    if (len > 1e-12) U.row(i) /= len;
    else U.row(i).setZero();
  }
  const KMeansResult km = kmeans(U, k, options.kmeans);
  // Number clusters by first appearance so results read the same across runs.
  std::vector<int> remap(static_cast<size_t>(km.centers.rows()), -1);
  int next = 0;
  r.labels.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    int& m = remap[static_cast<size_t>(km.assignment[i])];
    if (m < 0) m = next++;
    r.labels[i] = m;
  }
  r.k = next;
  return r;
}

}  // namespace partsynth
