#pragma once
/// Gaussian curvature by the angle-deficit method (thesis §3.1.1; Gatzke & Grimm 2006 survey;
/// Meyer et al. 2003): at a vertex, K = (2π − Σ corner angles) / (A/3), A the area of the
/// incident faces. On boundary vertices (on an edge used by exactly one face) the deficit is
/// π − Σ angles (the discrete geodesic curvature of the boundary), so Gauss–Bonnet
/// Σ deficits = 2π χ holds on surfaces with boundary too. Edges used by 3+ faces (non-manifold)
/// count as interior.
#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

/// Per vertex: integrated curvature (angle deficit), 0 for vertices used by no face. Sums to
/// 4π on a closed genus-0 surface. #V.
Eigen::VectorXd vertex_angle_deficits(const Mesh& mesh);

/// Per vertex: deficit / (A/3) (curvature density, 1/length²); 0 where that area is 0. #V.
Eigen::VectorXd vertex_gaussian_curvature(const Mesh& mesh);

/// The "gc" feature: per face the mean of its corners' curvature density, made dimensionless by
/// the shape's total area (K·A_total/4π: 1 on any round sphere) and compressed by
/// sign(x)·log(1 + |x|) so corner spikes do not swamp the flat regions. Invariant under
/// rotation, translation and uniform scale. #F, finite.
Eigen::VectorXd gaussian_curvature_feature(const Mesh& mesh);

}  // namespace partsynth
