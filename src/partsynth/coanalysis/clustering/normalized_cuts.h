#pragma once
/// Spectral clustering of an affinity matrix by normalized cuts (thesis §2.4, eq. 2.26–2.31,
/// Ng–Jordan–Weiss 2002), the last step of segment clustering (§4.2.3).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "partsynth/geometry/kmeans.h"

namespace partsynth {

struct NormalizedCutsOptions {
  int max_auto_clusters = 12;        ///< upper bound of the eigengap estimate
  KMeansOptions kmeans{100, 10, 1};  ///< k-means of the embedded rows (§2.4 step 4)
  /// Up to this many nodes the eigenvectors come from a dense solve (exact, O(n³)); above, from
  /// Spectra's Lanczos solver on the sparse matrix (O(nnz) per iteration).
  int dense_limit = 600;
};

/// The spectral embedding of normalized cuts: the eigenvectors of L_sym = I − D^{-1/2} A D^{-1/2}
/// (eq. 2.31) with the `count` smallest eigenvalues.
struct SpectralEmbedding {
  Eigen::VectorXd eigenvalues;   ///< ascending, `count` of them
  Eigen::MatrixXd eigenvectors;  ///< n × count
};

/// L_sym's `count` smallest eigenpairs. Above options.dense_limit nodes they are the largest of
/// D^{-1/2} A D^{-1/2} (eigenvalue μ = 1 − λ) found by Spectra's SymEigsSolver; when that does not
/// converge, the dense solve is used if n <= 8 dense_limit, otherwise an Error is thrown. Nodes of
/// zero degree contribute nothing (a zero row of the normalized matrix).
/// @param A  n × n symmetric, non-negative, finite; 1 <= count <= n
SpectralEmbedding laplacian_eigenvectors(const Eigen::SparseMatrix<double>& A, int count,
                                         const NormalizedCutsOptions& options = {});

struct NormalizedCutsResult {
  Eigen::VectorXi labels;  ///< cluster 0..k-1 per node, every cluster non-empty
  int k = 0;               ///< clusters found (may be below the request when points coincide)
  Eigen::VectorXd
      eigenvalues;  ///< ascending smallest eigenvalues of L_sym (k, or the auto range + 1)
  Eigen::MatrixXd embedding;  ///< n × k: the eigenvector rows normalized to unit length (NJW)
};

/// The eigengap estimate of the number of clusters: the k in [2, min(n, kmax)] maximizing
/// λ_{k+1} − λ_k (λ_{n+1} taken as 2, the upper bound of L_sym's spectrum); 1 when n = 1.
/// @param eigenvalues  ascending, at least min(n, kmax + 1) of them
int eigengap_clusters(const Eigen::VectorXd& eigenvalues, Eigen::Index n, int kmax);

/// Cluster the n nodes of affinity matrix A into k clusters: the spectral embedding above with
/// k columns, rows normalized to unit length (NJW), k-means on the rows. Nodes of zero degree keep
/// a zero row. With auto_k, k is eigengap_clusters(…, max_auto_clusters); `k` is ignored.
/// @throws UsageError when k > n (without auto_k: more clusters asked for than segments);
///         PreconditionError when n = 0, k < 1 (without auto_k) or A is not square.
NormalizedCutsResult normalized_cuts(const Eigen::SparseMatrix<double>& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options = {});

/// The same for a dense affinity matrix.
NormalizedCutsResult normalized_cuts(const Eigen::MatrixXd& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options = {});

}  // namespace partsynth
