#pragma once
/// Cotangent Laplacian of a triangle mesh (Pinkall & Polthier 1993; Meyer et al. 2003), used by
/// the conformal factor of thesis eq. 3.1 (Ben-Chen & Gotsman 2008).
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace partsynth {

struct CotangentOptions {
  /// Cotangents are clamped to [-cot_limit, cot_limit] so that needle and zero-area triangles
  /// give finite weights (a triangle angle of ~1e-4 rad).
  double cot_limit = 1e4;
  /// Clamp each edge weight w_ij = (cot α_ij + cot β_ij) / 2 to >= 0 (obtuse neighbourhoods give
  /// negative weights); the Laplacian is then a graph Laplacian, positive semi-definite.
  bool nonnegative = false;
  /// Added to every edge weight (after clamping), so the graph stays connected where all
  /// cotangent weights vanish (degenerate faces). 0 = exact cotangent weights.
  double min_weight = 0;
};

/// The #V by #V positive semi-definite cotangent Laplacian: L(i,j) = -w_ij for each mesh edge,
/// L(i,i) = Σ_j w_ij, so L·1 = 0 and (LΦ)_i = Σ_j w_ij (Φ_i − Φ_j). Edges shared by several faces
/// (non-manifold) sum the cotangents of every opposite angle; boundary edges have one.
/// @param V #V by 3, @param F #F by 3 with indices in [0, #V). @throws PreconditionError otherwise.
Eigen::SparseMatrix<double> cotangent_laplacian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                                const CotangentOptions& options = {});

}  // namespace partsynth
