#pragma once
/// Spectral clustering of an affinity matrix by normalized cuts (thesis §2.4, eq. 2.26–2.31,
/// Ng–Jordan–Weiss 2002), the last step of segment clustering (§4.2.3).
#include <Eigen/Core>

#include "partsynth/coanalysis/kmeans.h"

namespace partsynth {

struct NormalizedCutsOptions {
  int max_auto_clusters = 12;  ///< upper bound of the eigengap estimate
  KMeansOptions kmeans{100, 10, 1};  ///< k-means of the embedded rows (§2.4 step 4)
};

struct NormalizedCutsResult {
  Eigen::VectorXi labels;       ///< cluster 0..k-1 per node, every cluster non-empty
  int k = 0;                    ///< clusters found (may be below the request when points coincide)
  Eigen::VectorXd eigenvalues;  ///< ascending eigenvalues of L_sym
};

/// Cluster the n nodes of affinity matrix A into k clusters: L_sym = I − D^{-1/2} A D^{-1/2}
/// (eq. 2.31), the eigenvectors of its k smallest eigenvalues (Eigen's dense
/// SelfAdjointEigenSolver: n is the number of segments, a few hundred), rows normalized to unit
/// length (NJW), k-means on the rows. Nodes of zero degree keep a zero row.
/// With auto_k, k is the eigengap estimate: the k in [2, min(n, max_auto_clusters)] maximizing
/// λ_{k+1} − λ_k (λ_{n+1} taken as 2, the upper bound of L_sym's spectrum); `k` is ignored.
/// @param A  n × n symmetric, non-negative, finite
/// @throws UsageError when n = 0, k < 1 or k > n (without auto_k), or A is not square.
NormalizedCutsResult normalized_cuts(const Eigen::MatrixXd& A, int k, bool auto_k,
                                     const NormalizedCutsOptions& options = {});

}  // namespace partsynth
