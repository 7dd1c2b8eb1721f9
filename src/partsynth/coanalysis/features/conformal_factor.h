#pragma once
/// Conformal factor (thesis §3.1.1 eq. 3.1; Ben-Chen & Gotsman 2008, "Characterizing shape using
/// conformal factors"): the solution Φ of L Φ = K^t − K^o, where L is the cotangent Laplacian,
/// K^o the vertex angle deficits (integrated Gaussian curvature) and K^t the target curvature:
/// the component's total curvature spread in proportion to vertex area (so the right-hand side
/// sums to zero on each component and the system is consistent).
///
/// Robustness choices: cotangent weights clamped to >= 0 plus 1e-8 (a graph Laplacian that is
/// positive semi-definite and connected on every component — exact cotangents on well-shaped,
/// non-obtuse meshes); the null space (one constant per component) fixed by pinning one vertex
/// per component, the system solved with Eigen's SimplicialLDLT, then Φ shifted to zero
/// area-weighted mean on each component. Components are the mesh's own (face-connected), not
/// bridged: Φ of separate parts are independent. Invariant under rotation, translation and
/// uniform scale (cotangents and angles are).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct ConformalFactorResult {
  Eigen::VectorXd phi;            ///< #V conformal factor (0 on vertices used by no face)
  Eigen::SparseMatrix<double> L;  ///< the Laplacian used
  Eigen::VectorXd rhs;            ///< K^t − K^o, #V
  bool solved = true;             ///< false when the factorization failed (phi is then 0)
};

/// Per-vertex conformal factor (see the file comment). Precondition: a valid mesh.
ConformalFactorResult vertex_conformal_factor(const Mesh& mesh);

/// The "cf" feature: per face the mean of its corners' Φ. #F, finite.
Eigen::VectorXd conformal_factor_feature(const Mesh& mesh);

}  // namespace partsynth
