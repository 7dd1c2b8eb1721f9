#pragma once
/// Principal component analysis of 3D point sets (thesis §4.3.1: OBB axes of parts, contact
/// vectors).
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// Principal axes of a 3D point set.
///
/// Conventions (stable, so results can be compared and cached):
/// - `axes` columns are the principal directions ordered by eigenvalue DESCENDING; they are
///   orthonormal and right-handed (det = +1).
/// - Sign: in columns 0 and 1 the component of largest magnitude is positive (on an exact tie the
///   lowest coordinate index wins); column 2 = column 0 × column 1.
/// - `eigenvalues` are those of the population covariance (sum divided by N), descending, >= 0.
///   Eigenvalues that are zero up to rounding (see pca3_from_covariance) are set to exactly 0.
/// - Degenerate sets: a single (or repeated) point gives the identity axes and zero eigenvalues;
///   collinear points give the line as column 0 and a canonical completion as column 1
///   (column 0 × the coordinate axis least aligned with it, normalised); coplanar points give the
///   plane normal as column 2.
struct Pca3 {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
};

/// Flip v so that its largest-magnitude component is positive (lowest index on ties): the sign
/// convention of Pca3's first two axes, shared with the OBB refinement.
void canonical_axis_sign(Eigen::Vector3d& v);

/// PCA of a point set (thesis §4.3.1: "We use PCA on the points of the part").
/// @param points  #N by 3, N >= 1, finite.
/// @throws PreconditionError when points does not have 3 columns, is empty or is not finite.
Pca3 pca3(const Eigen::MatrixXd& points);

/// PCA of the rows `rows` of `points` (no copy). Repeated indices count repeatedly.
/// @param points  #V by 3; @param rows  indices into points, non-empty, each in [0, #V).
/// @throws PreconditionError on an empty index list, an index out of range, a wrong column count or
///         non-finite coordinates.
Pca3 pca3(const Eigen::MatrixXd& points, const std::vector<int>& rows);

/// PCA from precomputed moments (thesis §4.3.1; used by the OBB tree, which accumulates moments
/// itself, and for contact vectors from intersection points): eigen-decomposition of `covariance`
/// (symmetric 3 by 3, population covariance) with the conventions of Pca3. `mean` is copied into
/// the result and sets the scale below which eigenvalues count as rounding noise: an eigenvalue λ_k
/// (k = 1, 2) is set to 0 when λ_k <= 1e-12·λ_0 + 1e-13·|mean|_∞·sqrt(λ_0); all are 0 when λ_0 <=
/// (1e-13·|mean|_∞)². Uses Eigen::SelfAdjointEigenSolver::compute (iterative; more accurate than
/// computeDirect when eigenvalues nearly coincide).
/// @throws PreconditionError when mean or covariance is not finite.
Pca3 pca3_from_covariance(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance);

/// Faster variant of pca3_from_covariance (same conventions and thresholds) using Eigen's
/// closed-form SelfAdjointEigenSolver::computeDirect, about 3× faster. Less accurate when
/// eigenvalues nearly coincide: the axes are still orthonormal, right-handed and signed by the
/// convention, but may deviate by more than rounding inside a near-tied plane. Falls back to the
/// iterative solver if the closed form returns non-finite values. Used for small OBB-tree nodes,
/// where any orthonormal frame gives a valid bounding box.
/// @throws PreconditionError when mean or covariance is not finite.
Pca3 pca3_from_covariance_direct(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance);

/// True when eigenvalues i and j of `pca` are within `rel_tol` of each other:
/// |λ_i − λ_j| <= rel_tol · max(λ_i, λ_j) (two zero eigenvalues are tied). The axes spanning tied
/// eigenvalues can turn freely in their plane, so anything read off one of them alone (e.g. the
/// angle θ of thesis §4.3.2) is an artefact; THESIS-NOTES 7 suggests rel_tol ≈ 0.15.
/// @param i, j  in [0, 3); @param rel_tol  >= 0.
/// @throws PreconditionError when i or j is out of range or rel_tol < 0.
bool axes_ambiguous(const Pca3& pca, int i, int j, double rel_tol = 0.15);

/// Same test on a descending eigenvalue (variance) triple, e.g. Obb::variances.
/// @throws PreconditionError when i or j is out of range or rel_tol < 0.
bool eigenvalues_tied(const Eigen::Vector3d& eigenvalues, int i, int j, double rel_tol = 0.15);

}  // namespace partsynth
