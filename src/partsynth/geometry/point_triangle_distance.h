#pragma once
/// Closest points and distances between points, segments and triangles (Ericson, "Real-Time
/// Collision Detection", §5.1.5 and §5.1.9), for the near-touching ("gap") adjacency of parts
/// in thesis §4.3.1.
#include <Eigen/Core>

namespace partsynth {

/// The Voronoi region of the triangle (a, b, c) = (0, 1, 2) that contains the query point.
enum class TriangleFeature { Vertex0, Vertex1, Vertex2, Edge01, Edge12, Edge20, Face };

struct PointTriangleResult {
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();  ///< closest point on the triangle
  double squared_distance = 0.0;
  TriangleFeature feature = TriangleFeature::Face;  ///< where `closest` lies
};

/// Closest point on triangle (a, b, c) to p (Ericson §5.1.5, Voronoi-region walk).
/// A degenerate (zero-area) triangle is treated as the union of its three edges.
PointTriangleResult closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                              const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Squared distance from p to triangle (a, b, c).
double point_triangle_squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct SegmentSegmentResult {
  Eigen::Vector3d on_first = Eigen::Vector3d::Zero();   ///< p1 + s·(q1 − p1)
  Eigen::Vector3d on_second = Eigen::Vector3d::Zero();  ///< p2 + t·(q2 − p2)
  double s = 0.0, t = 0.0;                              ///< in [0, 1]
  double squared_distance = 0.0;
};

/// Closest points between segments p1q1 and p2q2 (Ericson §5.1.9); handles zero-length and
/// parallel segments (then one of the closest pairs is returned).
SegmentSegmentResult closest_points_between_segments(const Eigen::Vector3d& p1,
                                                     const Eigen::Vector3d& q1,
                                                     const Eigen::Vector3d& p2,
                                                     const Eigen::Vector3d& q2);

struct TriangleDistanceResult {
  double distance = 0.0;                           ///< >= 0
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero();  ///< closest point on triangle A
  Eigen::Vector3d on_b = Eigen::Vector3d::Zero();  ///< closest point on triangle B
};

/// Distance between triangles A = (a0, a1, a2) and B = (b0, b1, b2) with a closest pair.
/// Intersecting triangles (tri_tri_intersection with its default tolerance) have distance 0 and
/// on_a = on_b = a point of the intersection; otherwise the minimum over the 6 vertex–triangle
/// and 9 edge–edge distances (which is exact for disjoint triangles).
TriangleDistanceResult triangle_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                         const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// triangle_distance(...).distance: the gap between two faces, for "parts that nearly touch".
double min_distance_between_triangles(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                      const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                                      const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

}  // namespace partsynth
