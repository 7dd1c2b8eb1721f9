#include "partsynth/geometry/triangle_intersection.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "partsynth/geometry/point_triangle_distance.h"

using namespace partsynth;
using Vec = Eigen::Vector3d;

namespace {
// A: the triangle (0,0,0), (4,0,0), (0,4,0) in the plane z = 0.
const Vec A0(0, 0, 0), A1(4, 0, 0), A2(0, 4, 0);

TriTriResult with_a(const Vec& b0, const Vec& b1, const Vec& b2) {
  return tri_tri_intersection(A0, A1, A2, b0, b1, b2);
}

/// The segment {p0, p1} equals {u, v} in either order.
void expect_segment(const TriTriResult& r, const Vec& u, const Vec& v, double tol = 1e-12) {
  const double same = (r.p0 - u).norm() + (r.p1 - v).norm();
  const double swapped = (r.p0 - v).norm() + (r.p1 - u).norm();
  EXPECT_LT(std::min(same, swapped), tol)
      << "p0 " << r.p0.transpose() << " p1 " << r.p1.transpose();
}

/// Every point of `want` occurs among r.points and vice versa.
void expect_points(const TriTriResult& r, const std::vector<Vec>& want, double tol = 1e-12) {
  ASSERT_EQ(r.num_points, static_cast<int>(want.size()));
  for (const Vec& w : want) {
    bool found = false;
    for (int i = 0; i < r.num_points; ++i)
      found = found || (r.points[static_cast<size_t>(i)] - w).norm() < tol;
    EXPECT_TRUE(found) << "missing " << w.transpose();
  }
}
}  // namespace

TEST(TriTri, CrossingTrianglesGiveKnownSegment) {
  // B in the plane y = 1 crosses z = 0 between x = 4/3 and 8/3, inside A (A spans x in [0, 3]).
  const TriTriResult r = with_a(Vec(1, 1, -1), Vec(3, 1, -1), Vec(2, 1, 2));
  ASSERT_TRUE(r.intersect);
  EXPECT_FALSE(r.coplanar);
  expect_segment(r, Vec(4.0 / 3, 1, 0), Vec(8.0 / 3, 1, 0));
  EXPECT_EQ(r.num_points, 2);
}

TEST(TriTri, PartialOverlapTakesOneEndpointFromEachTriangle) {
  // B meets z = 0 on x in [8/3, 16/3]; A meets y = 1 on x in [0, 3]: overlap [8/3, 3].
  const TriTriResult r = with_a(Vec(2, 1, -1), Vec(6, 1, -1), Vec(4, 1, 2));
  ASSERT_TRUE(r.intersect);
  expect_segment(r, Vec(8.0 / 3, 1, 0), Vec(3, 1, 0));
  // Swapping the triangles gives the same segment.
  const TriTriResult s =
      tri_tri_intersection(Vec(2, 1, -1), Vec(6, 1, -1), Vec(4, 1, 2), A0, A1, A2);
  ASSERT_TRUE(s.intersect);
  expect_segment(s, Vec(8.0 / 3, 1, 0), Vec(3, 1, 0));
}

TEST(TriTri, SeparatedTriangles) {
  EXPECT_FALSE(with_a(Vec(0, 0, 1), Vec(1, 0, 2), Vec(0, 1, 1.5)).intersect);  // all above
  // B crosses A's plane, but on y = 1 beyond A's edge (x in [5, 7] vs A's [0, 3]).
  EXPECT_FALSE(with_a(Vec(5, 1, -1), Vec(7, 1, -1), Vec(6, 1, 2)).intersect);
  // Just past A's hypotenuse x + y = 4.
  EXPECT_FALSE(with_a(Vec(2.01, 2.01, -1), Vec(3, 3, -1), Vec(2.5, 2.5, 1)).intersect);
}

TEST(TriTri, TouchingAtAVertex) {
  // B's vertex on A's interior, the rest above.
  const TriTriResult r = with_a(Vec(1, 1, 0), Vec(2, 1, 1), Vec(1, 2, 1));
  ASSERT_TRUE(r.intersect);
  EXPECT_FALSE(r.coplanar);
  EXPECT_EQ(r.num_points, 1);
  EXPECT_LT((r.p0 - Vec(1, 1, 0)).norm(), 1e-12);
  EXPECT_LT((r.p1 - Vec(1, 1, 0)).norm(), 1e-12);
  // Vertex to vertex.
  const TriTriResult v = with_a(Vec(0, 0, 0), Vec(-1, 0, 1), Vec(0, -1, 1));
  ASSERT_TRUE(v.intersect);
  EXPECT_LT((v.p0 - A0).norm(), 1e-12);
  // Lifted by 1e-3: no contact.
  EXPECT_FALSE(with_a(Vec(1, 1, 1e-3), Vec(2, 1, 1), Vec(1, 2, 1)).intersect);
}

TEST(TriTri, EdgeLyingInTheOtherPlane) {
  // B's edge (1,1,0)-(2,1,0) lies in A's plane inside A: the segment is that edge.
  const TriTriResult r = with_a(Vec(1, 1, 0), Vec(2, 1, 0), Vec(1.5, 1, 3));
  ASSERT_TRUE(r.intersect);
  EXPECT_FALSE(r.coplanar);
  expect_segment(r, Vec(1, 1, 0), Vec(2, 1, 0));
}

TEST(TriTri, CoplanarOverlapReturnsOverlapPolygon) {
  // B = A shifted by (1, 1): the overlap is the triangle (1,1), (3,1), (1,3).
  const TriTriResult r = with_a(Vec(1, 1, 0), Vec(5, 1, 0), Vec(1, 5, 0));
  ASSERT_TRUE(r.intersect);
  EXPECT_TRUE(r.coplanar);
  expect_points(r, {Vec(1, 1, 0), Vec(3, 1, 0), Vec(1, 3, 0)});
  expect_segment(r, Vec(3, 1, 0), Vec(1, 3, 0));  // farthest pair
  // B inside A: B's own vertices.
  expect_points(with_a(Vec(1, 1, 0), Vec(2, 1, 0), Vec(1, 2, 0)),
                {Vec(1, 1, 0), Vec(2, 1, 0), Vec(1, 2, 0)});
  // Sharing an edge (B mirrored below the x axis): the shared edge.
  const TriTriResult e = with_a(Vec(0, 0, 0), Vec(4, 0, 0), Vec(0, -4, 0));
  ASSERT_TRUE(e.intersect);
  expect_points(e, {Vec(0, 0, 0), Vec(4, 0, 0)});
}

TEST(TriTri, CoplanarStarOfDavidGivesHexagon) {
  const double s = std::sqrt(3.0);
  const Vec a0(0, 2, 0), a1(-s, -1, 0), a2(s, -1, 0);
  const TriTriResult r = tri_tri_intersection(a0, a1, a2, -a0, -a1, -a2);
  ASSERT_TRUE(r.intersect);
  EXPECT_TRUE(r.coplanar);
  ASSERT_EQ(r.num_points, 6);
  for (int i = 0; i < 6; ++i) {
    const Vec& p = r.points[static_cast<size_t>(i)];
    EXPECT_NEAR(p.norm(), 2.0 / s, 1e-12);  // hexagon vertices at radius 2/√3
    EXPECT_LT(point_triangle_squared_distance(p, a0, a1, a2), 1e-24);
    EXPECT_LT(point_triangle_squared_distance(p, -a0, -a1, -a2), 1e-24);
  }
}

TEST(TriTri, CoplanarDisjoint) {
  const TriTriResult r = with_a(Vec(5, 5, 0), Vec(6, 5, 0), Vec(5, 6, 0));
  EXPECT_FALSE(r.intersect);
  EXPECT_FALSE(with_a(Vec(2.1, 2.1, 0), Vec(4, 2.1, 0), Vec(2.1, 4, 0)).intersect);
}

TEST(TriTri, ScaleInvariant) {
  for (double k : {1e-6, 1e6}) {
    const TriTriResult r = tri_tri_intersection(k * A0, k * A1, k * A2, k * Vec(1, 1, -1),
                                                k * Vec(3, 1, -1), k * Vec(2, 1, 2));
    ASSERT_TRUE(r.intersect);
    expect_segment(r, k * Vec(4.0 / 3, 1, 0), k * Vec(8.0 / 3, 1, 0), 1e-12 * k);
    EXPECT_FALSE(tri_tri_intersection(k * A0, k * A1, k * A2, k * Vec(1, 1, 1e-3), k * Vec(2, 1, 1),
                                      k * Vec(1, 2, 1))
                     .intersect);
  }
}

TEST(TriTri, DegenerateTriangleNeverIntersects) {
  EXPECT_FALSE(with_a(Vec(1, 1, -1), Vec(1, 1, 1), Vec(1, 1, 0)).intersect);  // collinear
  EXPECT_FALSE(with_a(Vec(1, 1, 0), Vec(1, 1, 0), Vec(1, 1, 0)).intersect);   // a point
}

namespace {
/// Where segment pq crosses triangle (a, b, c) (Möller–Trumbore), if it does.
bool segment_hits_triangle(const Vec& p, const Vec& q, const Vec& a, const Vec& b, const Vec& c,
                           Vec& hit) {
  const Vec d = q - p, e1 = b - a, e2 = c - a;
  const Vec h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return false;
  const Vec s = p - a;
  const double u = s.dot(h) / det;
  const Vec qv = s.cross(e1);
  const double v = d.dot(qv) / det, t = e2.dot(qv) / det;
  if (u < 0 || v < 0 || u + v > 1 || t < 0 || t > 1) return false;
  hit = p + t * d;
  return true;
}
}  // namespace

TEST(TriTri, RandomPairsAgreeWithEdgePiercingReference) {
  // Generic (non-coplanar) triangles intersect iff an edge of one pierces the other; the
  // piercing points are the ends of the intersection segment.
  std::srand(12345);
  auto rnd = [] { return Vec::Random(); };  // entries in [-1, 1]
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec T[6] = {rnd(), rnd(), rnd(), rnd(), rnd(), rnd()};
    std::vector<Vec> pierce;
    Vec x;
    for (int i = 0; i < 3; ++i) {
      if (segment_hits_triangle(T[i], T[(i + 1) % 3], T[3], T[4], T[5], x)) pierce.push_back(x);
      if (segment_hits_triangle(T[3 + i], T[3 + (i + 1) % 3], T[0], T[1], T[2], x))
        pierce.push_back(x);
    }
    const TriTriResult r = tri_tri_intersection(T[0], T[1], T[2], T[3], T[4], T[5]);
    ASSERT_EQ(r.intersect, !pierce.empty()) << "trial " << trial;
    if (!r.intersect) continue;
    ++hits;
    EXPECT_FALSE(r.coplanar);
    for (const Vec& p : {r.p0, r.p1}) {
      EXPECT_LT(point_triangle_squared_distance(p, T[0], T[1], T[2]), 1e-18) << "trial " << trial;
      EXPECT_LT(point_triangle_squared_distance(p, T[3], T[4], T[5]), 1e-18) << "trial " << trial;
    }
    // Every piercing point lies on the segment p0p1 (the segment is the whole intersection).
    for (const Vec& p : pierce) {
      const Vec d = r.p1 - r.p0;
      const double t =
          d.squaredNorm() > 0 ? std::clamp((p - r.p0).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      EXPECT_LT((r.p0 + t * d - p).norm(), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(hits, 300);
}
