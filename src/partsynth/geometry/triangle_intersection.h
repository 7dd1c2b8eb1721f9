#pragma once
/// Triangle–triangle intersection after Möller, "A Fast Triangle-Triangle Intersection Test"
/// (1997), with the intersection segment; used for multi-mesh adjacency (thesis §4.3.1).
#include <array>

#include <Eigen/Core>

namespace partsynth {

/// Result of tri_tri_intersection.
struct TriTriResult {
  bool intersect = false;  ///< the triangles share at least one point (within tolerance)
  bool coplanar = false;   ///< they were handled as coplanar (only meaningful when intersect)
  /// Non-coplanar: endpoints of the intersection segment (p0 == p1 when they touch at a point).
  /// Coplanar: the two points of `points` farthest apart (equal when they touch at a point).
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  /// Non-coplanar: p0 and p1 (1 point when they coincide within tolerance).
  /// Coplanar: the vertices of the overlap region (a convex polygon, in order around it; 1 point
  /// when touching at a vertex, 2 along a shared edge piece), at most 6.
  int num_points = 0;
  std::array<Eigen::Vector3d, 6> points{};
};

/// Intersection of triangles A = (a0, a1, a2) and B = (b0, b1, b2) (thesis §4.3.1, [Möl97]).
///
/// Möller's interval method: reject when all vertices of one triangle lie strictly on one side of
/// the other's plane; otherwise each triangle meets the other's plane in a segment on the line
/// L = plane A ∩ plane B, and the triangles intersect iff the two segments overlap on L (the
/// overlap is the returned segment). Signed plane distances with |d| < eps are snapped to 0 (as in
/// Möller's code, but with eps = rel_eps · (longest edge of the two triangles) instead of a fixed
/// 1e-6), so touching contacts (a vertex on a face, a shared edge) count as intersecting. When
/// all three distances of either triangle are 0 the triangles are coplanar: A is clipped against
/// the three edge half-planes of B (Sutherland–Hodgman, inclusive by eps) and the overlap
/// polygon is returned.
/// Precondition: both triangles non-degenerate. A triangle with area below 1e-14·L² (L = longest
/// edge) or non-finite coordinates never intersects anything.
TriTriResult tri_tri_intersection(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                  const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                                  const Eigen::Vector3d& b1, const Eigen::Vector3d& b2,
                                  double rel_eps = 1e-6);

}  // namespace partsynth
