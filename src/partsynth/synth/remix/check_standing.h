#pragma once
/// Plausibility check "stands under gravity": a shape put on level ground along `up` does not tip
/// over. The centre of mass is that of a thin shell of uniform density over the surface (every
/// triangle weighs its area: the meshes are not closed, so the enclosed volume is undefined),
/// projected along up onto the ground; the shape stands when that point lies inside the convex
/// hull of its ground contacts (the vertices within `ground_tolerance` of the lowest one).
#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "partsynth/synth/remix/check_result.h"

namespace partsynth {

/// How the standing test went for one mesh.
struct Standing {
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< surface centroid
  int ground_vertices = 0;  ///< vertices within the tolerance of the lowest
  int hull_vertices = 0;    ///< corners of their convex hull (1: a point, 2: a segment)
  /// Signed distance from the projected centre of mass to the hull's boundary, relative to the
  /// mesh's diagonal: > 0 inside (how far it may move before tipping), < 0 outside; a hull of one
  /// or two corners has no inside, so the margin is minus the distance to it.
  double margin = 0.0;
};

/// Standing of the faces of `mesh` (unused vertices ignored) on ground perpendicular to `up`.
/// ground_tolerance is relative to the diagonal.
Standing standing(const Mesh& mesh, const Eigen::Vector3d& up, double ground_tolerance);

/// "standing": value = standing(...).margin; passes when >= min_margin. `applies` says whether the
/// family stands at all (see remix options: decided from the collection's own shapes).
CheckResult check_standing(const Mesh& mesh, const Eigen::Vector3d& up, double ground_tolerance,
                           double min_margin, bool applies);

}  // namespace partsynth
