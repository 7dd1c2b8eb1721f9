#include "partsynth/geometry/point_triangle_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "partsynth/geometry/triangle_intersection.h"

namespace partsynth {
namespace {

using Vec = Eigen::Vector3d;

PointTriangleResult make(const Vec& p, const Vec& q, TriangleFeature f) {
  return {q, (p - q).squaredNorm(), f};
}

/// Closest point on segment ab to p, with t in [0, 1].
Vec closest_on_segment(const Vec& p, const Vec& a, const Vec& b, double& t) {
  const Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// Degenerate triangle: best of the three edges.
PointTriangleResult degenerate_closest(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
  const Vec* v[3] = {&a, &b, &c};
  const TriangleFeature edge[3] = {TriangleFeature::Edge01, TriangleFeature::Edge12,
                                   TriangleFeature::Edge20};
  const TriangleFeature vert[3] = {TriangleFeature::Vertex0, TriangleFeature::Vertex1,
                                   TriangleFeature::Vertex2};
  PointTriangleResult best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    double t = 0.0;
    const Vec q = closest_on_segment(p, *v[i], *v[j], t);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best.squared_distance) {
      const TriangleFeature f = t == 0.0 ? vert[i] : t == 1.0 ? vert[j] : edge[i];
      best = {q, d2, f};
    }
  }
  return best;
}

}  // namespace

PointTriangleResult closest_point_on_triangle(const Vec& p, const Vec& a, const Vec& b,
                                              const Vec& c) {
  const Vec ab = b - a, ac = c - a;
  const double scale2 = std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  if (!(ab.cross(ac).squaredNorm() > 1e-28 * scale2 * scale2))
    return degenerate_closest(p, a, b, c);

  const Vec ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return make(p, a, TriangleFeature::Vertex0);

  const Vec bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return make(p, b, TriangleFeature::Vertex1);

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return make(p, a + v * ab, TriangleFeature::Edge01);
  }

  const Vec cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return make(p, c, TriangleFeature::Vertex2);

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return make(p, a + w * ac, TriangleFeature::Edge20);
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return make(p, b + w * (c - b), TriangleFeature::Edge12);
  }

  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return make(p, a + v * ab + w * ac, TriangleFeature::Face);
}

double point_triangle_squared_distance(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
  return closest_point_on_triangle(p, a, b, c).squared_distance;
}

SegmentSegmentResult closest_points_between_segments(const Vec& p1, const Vec& q1, const Vec& p2,
                                                     const Vec& q2) {
  const Vec d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double tiny = 1e-24 * std::max({a, e, std::numeric_limits<double>::min()});
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) {
    // both points
  } else if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  SegmentSegmentResult out;
  out.s = s;
  out.t = t;
  out.on_first = p1 + s * d1;
  out.on_second = p2 + t * d2;
  out.squared_distance = (out.on_first - out.on_second).squaredNorm();
  return out;
}

TriangleDistanceResult triangle_distance(const Vec& a0, const Vec& a1, const Vec& a2, const Vec& b0,
                                         const Vec& b1, const Vec& b2) {
  TriangleDistanceResult out;
  const TriTriResult x = tri_tri_intersection(a0, a1, a2, b0, b1, b2);
  if (x.intersect) {
    out.distance = 0.0;
    out.on_a = out.on_b = x.p0;
    return out;
  }
  const Vec A[3] = {a0, a1, a2};
  const Vec B[3] = {b0, b1, b2};
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const PointTriangleResult ra = closest_point_on_triangle(A[i], b0, b1, b2);
    if (ra.squared_distance < best) {
      best = ra.squared_distance;
      out.on_a = A[i];
      out.on_b = ra.closest;
    }
    const PointTriangleResult rb = closest_point_on_triangle(B[i], a0, a1, a2);
    if (rb.squared_distance < best) {
      best = rb.squared_distance;
      out.on_a = rb.closest;
      out.on_b = B[i];
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const SegmentSegmentResult s =
          closest_points_between_segments(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]);
      if (s.squared_distance < best) {
        best = s.squared_distance;
        out.on_a = s.on_first;
        out.on_b = s.on_second;
      }
    }
  out.distance = std::sqrt(best);
  return out;
}

double min_distance_between_triangles(const Vec& a0, const Vec& a1, const Vec& a2, const Vec& b0,
                                      const Vec& b1, const Vec& b2) {
  return triangle_distance(a0, a1, a2, b0, b1, b2).distance;
}

}  // namespace partsynth
