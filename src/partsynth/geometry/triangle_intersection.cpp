#include "partsynth/geometry/triangle_intersection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace partsynth {
namespace {

using Vec = Eigen::Vector3d;

/// Points where a triangle (v, signed distances d, zeros snapped) meets the plane: vertices on it
/// and strict sign changes along edges. Returns 1 or 2 (the caller rejected the all-one-side case).
int plane_crossing(const Vec* v, const double* d, Vec* out) {
  int n = 0;
  for (int i = 0; i < 3; ++i)
    if (d[i] == 0.0) out[n++] = v[i];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if ((d[i] > 0.0 && d[j] < 0.0) || (d[i] < 0.0 && d[j] > 0.0))
      out[n++] = v[i] + (v[j] - v[i]) * (d[i] / (d[i] - d[j]));
  }
  return n;
}

bool same_side(const double* d) {
  return (d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0) || (d[0] < 0.0 && d[1] < 0.0 && d[2] < 0.0);
}

/// Coplanar case: clip A against B's edge half-planes (inward normals n_b × edge).
TriTriResult coplanar_overlap(const Vec* A, const Vec* B, const Vec& n_b, double eps) {
  TriTriResult r;
  r.coplanar = true;
  std::array<Vec, 8> poly{}, next{};
  int n = 3;
  for (int i = 0; i < 3; ++i) poly[static_cast<size_t>(i)] = A[i];
  for (int k = 0; k < 3 && n > 0; ++k) {
    const Vec& o = B[k];
    Vec m = n_b.cross(B[(k + 1) % 3] - o);
    const double len = m.norm();
    if (len == 0.0) continue;
    m /= len;
    int nn = 0;
    for (int i = 0; i < n; ++i) {
      const Vec& p = poly[static_cast<size_t>(i)];
      const Vec& q = poly[static_cast<size_t>((i + 1) % n)];
      const double dp = m.dot(p - o), dq = m.dot(q - o);
      const bool in_p = dp >= -eps, in_q = dq >= -eps;
      if (in_p) next[static_cast<size_t>(nn++)] = p;
      if (in_p != in_q) {
        const double t = std::clamp(dp / (dp - dq), 0.0, 1.0);
        next[static_cast<size_t>(nn++)] = p + t * (q - p);
      }
    }
    n = nn;
    poly = next;
  }
  // Drop repeated points (touching contacts collapse the polygon).
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec& p = poly[static_cast<size_t>(i)];
    bool dup = false;
    for (int j = 0; j < m && !dup; ++j) dup = (r.points[static_cast<size_t>(j)] - p).norm() <= eps;
    if (!dup && m < 6) r.points[static_cast<size_t>(m++)] = p;
  }
  r.num_points = m;
  if (m == 0) return r;
  r.intersect = true;
  r.p0 = r.p1 = r.points[0];
  double best = -1.0;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      const double d2 =
          (r.points[static_cast<size_t>(i)] - r.points[static_cast<size_t>(j)]).squaredNorm();
      if (d2 > best) {
        best = d2;
        r.p0 = r.points[static_cast<size_t>(i)];
        r.p1 = r.points[static_cast<size_t>(j)];
      }
    }
  return r;
}

}  // namespace

TriTriResult tri_tri_intersection(const Vec& a0, const Vec& a1, const Vec& a2, const Vec& b0,
                                  const Vec& b1, const Vec& b2, double rel_eps) {
  TriTriResult none;
  const Vec A[3] = {a0, a1, a2};
  const Vec B[3] = {b0, b1, b2};
  double L2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    L2 = std::max(L2, (A[(i + 1) % 3] - A[i]).squaredNorm());
    L2 = std::max(L2, (B[(i + 1) % 3] - B[i]).squaredNorm());
  }
  if (!std::isfinite(L2) || L2 == 0.0) return none;
  const double L = std::sqrt(L2);
  const double eps = rel_eps * L;
  Vec n_a = (a1 - a0).cross(a2 - a0);
  Vec n_b = (b1 - b0).cross(b2 - b0);
  const double len_a = n_a.norm(), len_b = n_b.norm();
  const double min_len = 2e-14 * L2;  // |n| = 2·area
  if (!(len_a > min_len) || !(len_b > min_len)) return none;
  n_a /= len_a;
  n_b /= len_b;

  // Signed distances of A's vertices to plane B, and of B's to plane A (Möller step 1–2).
  double da[3], db[3];
  for (int i = 0; i < 3; ++i) {
    da[i] = n_b.dot(A[i] - b0);
    if (std::abs(da[i]) < eps) da[i] = 0.0;
  }
  if (same_side(da)) return none;
  for (int i = 0; i < 3; ++i) {
    db[i] = n_a.dot(B[i] - a0);
    if (std::abs(db[i]) < eps) db[i] = 0.0;
  }
  if (same_side(db)) return none;

  const bool a_in_b = da[0] == 0.0 && da[1] == 0.0 && da[2] == 0.0;
  const bool b_in_a = db[0] == 0.0 && db[1] == 0.0 && db[2] == 0.0;
  Vec D = n_a.cross(n_b);
  const double dlen = D.norm();
  if (a_in_b || b_in_a || dlen < 1e-12) return coplanar_overlap(A, B, n_b, eps);
  D /= dlen;

  // Each triangle meets the other plane in a segment on L; compare their parameter intervals.
  Vec pa[2], pb[2];
  const int na = plane_crossing(A, da, pa);
  const int nb = plane_crossing(B, db, pb);
  if (na == 1) pa[1] = pa[0];
  if (nb == 1) pb[1] = pb[0];
  double ta[2] = {D.dot(pa[0]), D.dot(pa[1])};
  double tb[2] = {D.dot(pb[0]), D.dot(pb[1])};
  if (ta[0] > ta[1]) {
    std::swap(ta[0], ta[1]);
    std::swap(pa[0], pa[1]);
  }
  if (tb[0] > tb[1]) {
    std::swap(tb[0], tb[1]);
    std::swap(pb[0], pb[1]);
  }
  const bool lo_from_a = ta[0] >= tb[0];
  const bool hi_from_a = ta[1] <= tb[1];
  const double lo = lo_from_a ? ta[0] : tb[0];
  const double hi = hi_from_a ? ta[1] : tb[1];
  if (lo > hi + eps) return none;

  TriTriResult r;
  r.intersect = true;
  r.p0 = lo_from_a ? pa[0] : pb[0];
  r.p1 = hi_from_a ? pa[1] : pb[1];
  if (lo > hi) r.p0 = r.p1 = 0.5 * (r.p0 + r.p1);
  r.points[0] = r.p0;
  r.points[1] = r.p1;
  r.num_points = (r.p1 - r.p0).norm() <= eps ? 1 : 2;
  return r;
}

}  // namespace partsynth
