#include "partsynth/geometry/point_triangle_distance.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace partsynth;
using Vec = Eigen::Vector3d;

namespace {
const Vec a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);

void expect_closest(const Vec& p, const Vec& q, double d2, TriangleFeature f) {
  const PointTriangleResult r = closest_point_on_triangle(p, a, b, c);
  EXPECT_LT((r.closest - q).norm(), 1e-14) << "closest " << r.closest.transpose();
  EXPECT_NEAR(r.squared_distance, d2, 1e-14);
  EXPECT_EQ(r.feature, f);
  EXPECT_NEAR(point_triangle_squared_distance(p, a, b, c), d2, 1e-14);
}
}  // namespace

TEST(PointTriangle, AllSevenVoronoiRegions) {
  expect_closest(Vec(0.5, 0.5, 3), Vec(0.5, 0.5, 0), 9, TriangleFeature::Face);
  expect_closest(Vec(-1, -1, 1), a, 3, TriangleFeature::Vertex0);
  expect_closest(Vec(3, -1, 0), b, 2, TriangleFeature::Vertex1);
  expect_closest(Vec(-1, 3, 0), c, 2, TriangleFeature::Vertex2);
  expect_closest(Vec(1, -2, 1), Vec(1, 0, 0), 5, TriangleFeature::Edge01);
  expect_closest(Vec(2, 2, 1), Vec(1, 1, 0), 3, TriangleFeature::Edge12);
  expect_closest(Vec(-2, 1, 0), Vec(0, 1, 0), 4, TriangleFeature::Edge20);
  expect_closest(Vec(0.5, 0.25, 0), Vec(0.5, 0.25, 0), 0, TriangleFeature::Face);  // on it
}

TEST(PointTriangle, DegenerateTriangleUsesItsEdges) {
  // a = b: the triangle is the segment a–c.
  const PointTriangleResult r = closest_point_on_triangle(Vec(1, 1, 0), a, a, c);
  EXPECT_LT((r.closest - Vec(0, 1, 0)).norm(), 1e-14);
  EXPECT_NEAR(r.squared_distance, 1.0, 1e-14);
  EXPECT_TRUE(std::isfinite(closest_point_on_triangle(Vec(1, 1, 1), a, a, a).squared_distance));
}

TEST(SegmentSegment, SkewParallelAndDegenerate) {
  SegmentSegmentResult r =
      closest_points_between_segments(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0.5, -1, 1), Vec(0.5, 1, 1));
  EXPECT_NEAR(r.squared_distance, 1.0, 1e-14);
  EXPECT_LT((r.on_first - Vec(0.5, 0, 0)).norm(), 1e-14);
  EXPECT_LT((r.on_second - Vec(0.5, 0, 1)).norm(), 1e-14);
  // Clamped to endpoints.
  r = closest_points_between_segments(Vec(0, 0, 0), Vec(1, 0, 0), Vec(3, -1, 1), Vec(3, 1, 1));
  EXPECT_NEAR(r.squared_distance, 4.0 + 1.0, 1e-14);
  EXPECT_EQ(r.s, 1.0);
  // Parallel, overlapping in x: distance 1.
  r = closest_points_between_segments(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0.5, 1, 0), Vec(2, 1, 0));
  EXPECT_NEAR(r.squared_distance, 1.0, 1e-14);
  // Point to segment and point to point.
  r = closest_points_between_segments(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0.5, 2, 0), Vec(0.5, 2, 0));
  EXPECT_NEAR(r.squared_distance, 4.0, 1e-14);
  r = closest_points_between_segments(Vec(0, 0, 0), Vec(0, 0, 0), Vec(0, 3, 4), Vec(0, 3, 4));
  EXPECT_NEAR(r.squared_distance, 25.0, 1e-14);
}

TEST(TriangleDistance, ParallelTrianglesVertexFace) {
  const double d = min_distance_between_triangles(a, b, c, Vec(0.2, 0.2, 1.5), Vec(1, 0.2, 1.5),
                                                  Vec(0.2, 1, 1.5));
  EXPECT_NEAR(d, 1.5, 1e-14);
}

TEST(TriangleDistance, EdgeEdge) {
  // A's edge along the x axis (body toward −y, −z); B's edge along y at z = 1 (body upward).
  const Vec a0(-1, 0, 0), a1(1, 0, 0), a2(0, -1, -1);
  const Vec b0(0, -1, 1), b1(0, 1, 1), b2(0, 0, 2);
  const TriangleDistanceResult r = triangle_distance(a0, a1, a2, b0, b1, b2);
  EXPECT_NEAR(r.distance, 1.0, 1e-14);
  EXPECT_LT((r.on_a - Vec(0, 0, 0)).norm(), 1e-14);
  EXPECT_LT((r.on_b - Vec(0, 0, 1)).norm(), 1e-14);
  EXPECT_NEAR(min_distance_between_triangles(b0, b1, b2, a0, a1, a2), 1.0, 1e-14);
}

TEST(TriangleDistance, IntersectingTrianglesAreAtZero) {
  // Chain-link crossing: no vertex–face or edge–edge pair is at distance 0, yet they intersect.
  const Vec a0(-1, -1, 0), a1(1, -1, 0), a2(0.5, 2, 0);
  const Vec b0(0, 0, -1), b1(0, 0, 1), b2(0, 3, 0.5);
  const TriangleDistanceResult r = triangle_distance(a0, a1, a2, b0, b1, b2);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_LT(point_triangle_squared_distance(r.on_a, a0, a1, a2), 1e-24);
  EXPECT_LT(point_triangle_squared_distance(r.on_a, b0, b1, b2), 1e-24);
}
