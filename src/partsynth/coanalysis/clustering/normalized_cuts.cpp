// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (normalized cuts of small
// affinity matrices).
#include "partsynth/coanalysis/clustering/normalized_cuts.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

/// D^{-1/2} A D^{-1/2}.
SpMat normalized_affinity(const SpMat& A) {
  const Eigen::VectorXd deg = A * Eigen::VectorXd::Ones(A.cols());
  Eigen::VectorXd inv_sqrt(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    inv_sqrt[i] = deg[i] > 0 ? 1.0 / std::sqrt(deg[i]) : 0.0;
  return inv_sqrt.asDiagonal() * A * inv_sqrt.asDiagonal();
}

SpectralEmbedding dense_eigenvectors(const SpMat& M, int count) {
  Eigen::MatrixXd L = -Eigen::MatrixXd(M);
  L.diagonal().array() += 1.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(L);
  if (eig.info() != Eigen::Success) throw Error("normalized cuts: eigen decomposition failed");
  return {eig.eigenvalues().head(count), eig.eigenvectors().leftCols(count)};
}

}  // namespace

SpectralEmbedding laplacian_eigenvectors(const SpMat& A, int count,
                                         const NormalizedCutsOptions& options) {
  const Eigen::Index n = A.rows();
  if (count < 1 || count > n)
    throw PreconditionError("normalized cuts: " + std::to_string(count) + " eigenvectors of " +
                            std::to_string(n) + " nodes");
  const SpMat M = normalized_affinity(A);
  if (n <= options.dense_limit || count + 1 >= n) return dense_eigenvectors(M, count);
  Spectra::SparseSymMatProd<double> op(M);
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max(4 * count + 1, count + 60));
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> eigs(op, count, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 5000, 1e-7, Spectra::SortRule::LargestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    if (n <= 8L * options.dense_limit) return dense_eigenvectors(M, count);
    throw Error("normalized cuts: the sparse eigen-solve of " + std::to_string(n) +
                " segments did not converge");
  }
  // μ descending ⇔ λ = 1 − μ ascending.
  SpectralEmbedding e{Eigen::VectorXd::Ones(count) - eigs.eigenvalues(), eigs.eigenvectors()};
  return e;
}

int eigengap_clusters(const Eigen::VectorXd& eigenvalues, Eigen::Index n, int kmax_option) {
  if (n <= 1) return 1;
  const int kmax = static_cast<int>(std::min<Eigen::Index>(n, kmax_option));
  int k = 2;
  double best_gap = -1;
  for (int c = 2; c <= kmax; ++c) {
    const double next = c < n && c < eigenvalues.size() ? eigenvalues[c] : 2.0;
    const double gap = next - eigenvalues[c - 1];
    if (gap > best_gap) best_gap = gap, k = c;
  }
  return k;
}

NormalizedCutsResult normalized_cuts(const SpMat& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n) throw PreconditionError("normalized cuts: affinity matrix is not square");
  if (n == 0) throw PreconditionError("normalized cuts: no segments to cluster");
  if (!auto_k && k < 1)
    throw PreconditionError("normalized cuts: the number of clusters must be >= 1");
  if (!auto_k && k > n)
    throw UsageError("cannot make " + std::to_string(k) + " clusters from " + std::to_string(n) +
                     " segments (ask for fewer clusters or more segments)");
  NormalizedCutsResult r;
  SpectralEmbedding e;
  if (auto_k) {
    e = laplacian_eigenvectors(
        A, static_cast<int>(std::min<Eigen::Index>(n, options.max_auto_clusters + 1)), options);
    k = eigengap_clusters(e.eigenvalues, n, options.max_auto_clusters);
  } else {
    e = laplacian_eigenvectors(A, k, options);
  }
  r.eigenvalues = e.eigenvalues;
  Eigen::MatrixXd U = e.eigenvectors.leftCols(k);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double len = U.row(i).norm();
    if (len > 1e-12)
      U.row(i) /= len;
    else
      U.row(i).setZero();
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
  r.embedding = std::move(U);
  return r;
}

NormalizedCutsResult normalized_cuts(const Eigen::MatrixXd& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options) {
  if (A.cols() != A.rows())
    throw PreconditionError("normalized cuts: affinity matrix is not square");
  return normalized_cuts(SpMat(A.sparseView()), k, auto_k, options);
}

}  // namespace partsynth
