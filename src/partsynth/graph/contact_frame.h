#pragma once
/// Contact center, contact vectors and contact diameter of a set of contact points (thesis §4.3.1).
#include <vector>

#include <Eigen/Core>

#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Contact frame of `points` (thesis §4.3.1): center = mean; vectors = PCA, eigenvalues descending,
/// the last one the contact normal; diameter = diagonal of the points' range in the plane of the
/// first two vectors. The normal is oriented to point from q toward p (dot with `p_minus_q` ≥ 0),
/// which fixes its sign deterministically.
///
/// Degenerate point sets (documented fallback, `degenerate` = true): with fewer than 3 distinct
/// points or collinear points the PCA normal is undefined; the normal is then the component of
/// `p_minus_q` (the vector between the part centers) orthogonal to the points' line (or
/// `p_minus_q` itself for a single point), and the first vector the line direction (or any
/// orthogonal direction). Never produces NaN.
/// @param points  at least one point (throws PreconditionError when empty).
/// @param p_minus_q  c_p − c_q of the two parts; any non-zero vector when unknown.
Contact contact_from_points(const std::vector<Eigen::Vector3d>& points,
                            const Eigen::Vector3d& p_minus_q);

}  // namespace partsynth
