#pragma once
/// Spectral tools on an AffinityGraph (thesis §2.4): the smallest eigenvectors of the symmetric
/// normalized Laplacian L_sym = I − D^-1/2 W D^-1/2 of an induced subgraph, and the 2-way
/// normalized cut along the Fiedler vector (Shi & Malik 2000).
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/segmentation/affinity_graph.h"

namespace partsynth {

/// The k eigenvectors of L_sym with the smallest eigenvalues, for the subgraph of `g` induced by
/// `faces` (distinct face ids; only edges between them count). |faces| by k, columns ordered by
/// increasing eigenvalue, unit length. Up to 300 faces: dense eigendecomposition; above:
/// Spectra shift-invert with σ = −1e-3 (L_sym is singular, σ = 0 would not factorize) through
/// an Eigen SimplicialLDLT shift-solve operator (TOOLCHAIN.md pitfall 3). When Spectra does not
/// converge, the current Ritz vectors are returned (finite, possibly less accurate).
/// Precondition: 1 <= k <= |faces|. Faces with zero degree get rows of zeros in W (their L_sym
/// row is the identity row).
Eigen::MatrixXd smallest_eigenvectors(const AffinityGraph& g, const std::vector<int>& faces, int k,
                                      Eigen::VectorXd* eigenvalues = nullptr);

/// A 2-way split of a face set.
struct Bisection {
  bool ok = false;         ///< false when the set cannot be split (fewer than 2 faces)
  std::vector<char> side;  ///< per entry of `faces`: 0 or 1, both used when ok
  double ncut = 0;         ///< Ncut(A, B) within the induced subgraph (eq. 2.26, k = 2)
};

/// Split `faces` in two along the Fiedler vector v = D^-1/2 u₂ of L_sym: faces sorted by v, the
/// threshold with the lowest Ncut(A, B) of the induced subgraph (Shi & Malik's splitting point
/// search). Sets of 2+ faces always split; a disconnected set splits between its components.
Bisection fiedler_bisection(const AffinityGraph& g, const std::vector<int>& faces);

}  // namespace partsynth
