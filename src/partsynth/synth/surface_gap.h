#pragma once
/// The gap between two parts' surfaces near a contact (quality report of thesis §4.5 exchanges).
#include <Eigen/Core>
#include <vector>

#include "partsynth/core/mesh.h"

namespace partsynth {

/// Smallest distance between the vertices `vertices` of `mesh` that lie within `radius` of
/// `center` and the faces `faces` of `mesh` that come within 2·radius of it — the visible gap
/// between a placed part and the part it was aligned to (0 when they touch or interpenetrate at
/// a vertex). Exact: an AABB tree over the faces with branch-and-bound against the best distance
/// so far. When no vertex or no face is near, returns the distance from `center` to the nearest
/// of `vertices` (an upper bound; +inf when `vertices` is empty).
double surface_gap(const Mesh& mesh, const std::vector<int>& vertices,
                   const std::vector<int>& faces, const Eigen::Vector3d& center, double radius);

}  // namespace partsynth
