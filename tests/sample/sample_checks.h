#pragma once
// Independent geometric checks of generated shapes (they do not reuse the generator's code).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/core/shape.h"

namespace partsynth::sample::testing {

using Eigen::Vector3d;

/// One component of a shape as its own mesh (vertices compacted).
struct Part {
  int component = -1;
  std::string name;
  int label = -1;         ///< label of its first face
  bool one_label = true;  ///< every face carries `label`
  Mesh mesh;
  Vector3d lo, hi;  ///< axis-aligned bounds
  Vector3d centroid() const { return mesh.V.colwise().mean().transpose(); }
  Vector3d center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return (hi - lo).norm(); }
};

inline std::vector<Part> split_parts(const Shape& s) {
  const int nc = s.num_components();
  std::vector<Part> parts(nc);
  std::vector<std::vector<int>> faces(nc);
  for (int f = 0; f < s.num_faces(); ++f) faces[s.components[f]].push_back(f);
  for (int c = 0; c < nc; ++c) {
    Part& p = parts[c];
    p.component = c;
    p.name = c < static_cast<int>(s.component_names.size()) ? s.component_names[c] : "";
    std::vector<int> map(s.mesh.num_vertices(), -1);
    std::vector<int> used;
    p.mesh.F.resize(static_cast<int>(faces[c].size()), 3);
    for (size_t i = 0; i < faces[c].size(); ++i) {
      const int f = faces[c][i];
      if (i == 0) p.label = s.labels[f];
      if (s.labels[f] != p.label) p.one_label = false;
      for (int k = 0; k < 3; ++k) {
        const int v = s.mesh.F(f, k);
        if (map[v] < 0) {
          map[v] = static_cast<int>(used.size());
          used.push_back(v);
        }
        p.mesh.F(static_cast<int>(i), k) = map[v];
      }
    }
    p.mesh.V.resize(static_cast<int>(used.size()), 3);
    for (size_t i = 0; i < used.size(); ++i)
      p.mesh.V.row(static_cast<int>(i)) = s.mesh.V.row(used[i]);
    if (!used.empty()) {
      p.lo = p.mesh.V.colwise().minCoeff().transpose();
      p.hi = p.mesh.V.colwise().maxCoeff().transpose();
    }
  }
  return parts;
}

/// True when every directed edge appears exactly once and its reverse exactly once: the mesh is
/// closed (each edge in two faces) and consistently oriented.
inline bool closed_and_oriented(const Mesh& m) {
  std::vector<uint64_t> edges;
  edges.reserve(3 * m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = static_cast<uint32_t>(m.F(f, k)),
                     b = static_cast<uint32_t>(m.F(f, (k + 1) % 3));
      if (a == b) return false;
      edges.push_back(a << 32 | b);
    }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;  // repeated
  for (uint64_t e : edges) {
    const uint64_t rev = (e << 32) | (e >> 32);
    if (!std::binary_search(edges.begin(), edges.end(), rev)) return false;
  }
  return true;
}

inline double face_area(const Mesh& m, int f) {
  const Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

inline double min_face_area(const Mesh& m) {
  double a = INFINITY;
  for (int f = 0; f < m.num_faces(); ++f) a = std::min(a, face_area(m, f));
  return a;
}

inline double volume(const Mesh& m) {
  double v = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

/// Generalised winding number of p (van Oosterom–Strackee solid angles): ~1 inside, ~0 outside.
inline double winding_number(const Mesh& m, const Vector3d& p) {
  double w = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vector3d a = Vector3d(m.V.row(m.F(f, 0))) - p, b = Vector3d(m.V.row(m.F(f, 1))) - p,
                   c = Vector3d(m.V.row(m.F(f, 2))) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    w += 2 * std::atan2(num, den);
  }
  return w / (4 * std::numbers::pi);
}

/// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
inline double point_triangle_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                      const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * vb * denom + ac * vc * denom)).norm();
}

inline double point_mesh_distance(const Mesh& m, const Vector3d& p) {
  double d = INFINITY;
  for (int f = 0; f < m.num_faces(); ++f)
    d = std::min(
        d, point_triangle_distance(p, m.V.row(m.F(f, 0)), m.V.row(m.F(f, 1)), m.V.row(m.F(f, 2))));
  return d;
}

/// How two parts meet, measured on vertices: `gap` is the smallest distance from a vertex of one
/// part to the surface of the other (0 when some vertex lies inside the other part), `depth` the
/// largest distance of a vertex inside the other part from that part's surface.
struct Contact {
  double gap = INFINITY;
  double depth = 0;
  double depth_into_second = 0;  ///< largest depth of a vertex of the first part inside the second
};

inline Contact contact(const Part& a, const Part& b, double search) {
  Contact c;
  auto one_way = [&](const Part& p, const Part& q, double* directed) {
    for (int i = 0; i < p.mesh.num_vertices(); ++i) {
      const Vector3d v = p.mesh.V.row(i);
      if ((v.array() < q.lo.array() - search).any() || (v.array() > q.hi.array() + search).any())
        continue;
      const double d = point_mesh_distance(q.mesh, v);
      const bool inside = winding_number(q.mesh, v) > 0.5;
      c.gap = std::min(c.gap, inside ? 0.0 : d);
      if (inside) {
        c.depth = std::max(c.depth, d);
        *directed = std::max(*directed, d);
      }
    }
  };
  double reverse = 0;
  one_way(a, b, &c.depth_into_second);
  one_way(b, a, &reverse);
  return c;
}

inline double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

inline double stddev(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  double m = 0;
  for (double v : x) m += v / n;
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / (n - 1));
}

inline bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace partsynth::sample::testing
