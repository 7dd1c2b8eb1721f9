#include "partsynth/sample/primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth::sample {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;

Vector3d centroid(const Ring& r) {
  Vector3d c = Vector3d::Zero();
  for (const auto& p : r) c += p;
  return c / static_cast<double>(r.size());
}

/// Signed power: sign(v) |v|^e.
double spow(double v, double e) { return std::copysign(std::pow(std::abs(v), e), v); }
}  // namespace

Mesh loft(const std::vector<Ring>& rings) {
  const int nr = static_cast<int>(rings.size());
  if (nr < 2) throw PreconditionError("loft: need at least two rings");
  const bool pole_start = rings.front().size() == 1;
  const bool pole_end = rings.back().size() == 1;
  const int first = pole_start ? 1 : 0;
  const int last = pole_end ? nr - 2 : nr - 1;
  if (last < first) throw PreconditionError("loft: no ring between the poles");
  const int k = static_cast<int>(rings[first].size());
  if (k < 3) throw PreconditionError("loft: rings need at least 3 points");
  for (int r = first; r <= last; ++r)
    if (static_cast<int>(rings[r].size()) != k)
      throw PreconditionError("loft: ring " + std::to_string(r) + " has " +
                              std::to_string(rings[r].size()) + " points, expected " +
                              std::to_string(k));

  const int n_ring_verts = (last - first + 1) * k;
  Mesh m;
  m.V.resize(n_ring_verts + 2, 3);
  m.F.resize(2 * k * (last - first) + 2 * k, 3);
  int v = 0;
  for (int r = first; r <= last; ++r)
    for (int j = 0; j < k; ++j) m.V.row(v++) = rings[r][j].transpose();
  const int c_start = v++;
  const int c_end = v++;
  m.V.row(c_start) = (pole_start ? rings.front()[0] : centroid(rings[first])).transpose();
  m.V.row(c_end) = (pole_end ? rings.back()[0] : centroid(rings[last])).transpose();

  auto idx = [&](int r, int j) { return (r - first) * k + (j % k); };
  int f = 0;
  for (int r = first; r < last; ++r)
    for (int j = 0; j < k; ++j) {
      const int a = idx(r, j), b = idx(r + 1, j), c = idx(r + 1, j + 1), d = idx(r, j + 1);
      m.F.row(f++) << a, b, c;
      m.F.row(f++) << a, c, d;
    }
  for (int j = 0; j < k; ++j) {
    m.F.row(f++) << c_start, idx(first, j), idx(first, j + 1);
    m.F.row(f++) << c_end, idx(last, j + 1), idx(last, j);
  }
  if (signed_volume(m) < 0) flip_faces(m);
  return m;
}

double signed_volume(const Mesh& mesh) {
  double vol = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                   c = mesh.V.row(mesh.F(f, 2));
    vol += a.dot(b.cross(c));
  }
  return vol / 6.0;
}

void flip_faces(Mesh& mesh) { mesh.F.col(1).swap(mesh.F.col(2)); }

Mesh transformed(const Mesh& mesh, const Eigen::Affine3d& t) {
  Mesh out;
  out.F = mesh.F;
  out.V.resize(mesh.V.rows(), 3);
  for (int i = 0; i < mesh.num_vertices(); ++i)
    out.V.row(i) = (t * Vector3d(mesh.V.row(i).transpose())).transpose();
  if (t.linear().determinant() < 0) flip_faces(out);
  return out;
}

void deform(Mesh& mesh, const std::function<Vector3d(const Vector3d&)>& f) {
  for (int i = 0; i < mesh.num_vertices(); ++i)
    mesh.V.row(i) = f(Vector3d(mesh.V.row(i).transpose())).transpose();
}

Mesh lathe(const std::vector<Vector2d>& profile, int segments,
           const std::function<double(double, int)>& radial_scale) {
  if (profile.size() < 2) throw PreconditionError("lathe: need at least two profile points");
  if (segments < 3) throw PreconditionError("lathe: need at least 3 segments");
  std::vector<Ring> rings;
  rings.reserve(profile.size());
  const int n = static_cast<int>(profile.size());
  for (int i = 0; i < n; ++i) {
    const double r = profile[i].x(), y = profile[i].y();
    if (r <= 0) {
      if (i != 0 && i != n - 1)
        throw PreconditionError("lathe: zero radius inside the profile (ring " + std::to_string(i) +
                                ")");
      rings.push_back({Vector3d(0, y, 0)});
      continue;
    }
    Ring ring(segments);
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      const double s = radial_scale ? radial_scale(phi, i) : 1.0;
      ring[j] = Vector3d(r * s * std::cos(phi), y, r * s * std::sin(phi));
    }
    rings.push_back(std::move(ring));
  }
  return loft(rings);
}

Mesh frustum(double r_bottom, double r_top, double height, int segments) {
  return lathe({Vector2d(r_bottom, 0), Vector2d(r_top, height)}, segments);
}

namespace {
/// Rounded rectangle in the plane y: corner circles of radius rho around (±ax, ±az), q steps per
/// quarter, points counter-clockwise from +x towards +z, all xz coordinates multiplied by `scale`.
Ring rounded_rect(double ax, double az, double rho, double y, int q, double scale = 1.0) {
  Ring ring;
  ring.reserve(4 * (q + 1));
  for (int c = 0; c < 4; ++c) {
    const double cx = (c == 0 || c == 3) ? ax : -ax;
    const double cz = (c < 2) ? az : -az;
    for (int i = 0; i <= q; ++i) {
      const double a = (c + static_cast<double>(i) / q) * (kPi / 2);
      ring.emplace_back(scale * (cx + rho * std::cos(a)), y, scale * (cz + rho * std::sin(a)));
    }
  }
  return ring;
}
}  // namespace

Mesh rounded_box(const Vector3d& half, double corner_radius, double bevel, int segments,
                 int height_segments, bool bevel_bottom) {
  const double hx = half.x(), hy = half.y(), hz = half.z();
  if (!(hx > 0 && hy > 0 && hz > 0)) throw PreconditionError("rounded_box: non-positive size");
  const double rc = std::clamp(corner_radius, 1e-3 * std::min(hx, hz), 0.95 * std::min(hx, hz));
  const double rb = std::clamp(bevel, 0.0, std::min(0.8 * rc, (bevel_bottom ? 0.8 : 1.6) * hy));
  const int q = std::max(1, segments / 4);
  const int kb = rb > 0 ? std::max(1, segments / 8) : 0;
  const int hs = std::max(1, height_segments);
  const double ax = hx - rc, az = hz - rc, rho0 = rc - rb;

  std::vector<Ring> rings;
  // Bottom cap (concentric rings) and bevel.
  if (bevel_bottom) {
    for (double s : {1.0 / 3.0, 2.0 / 3.0}) rings.push_back(rounded_rect(ax, az, rho0, -hy, q, s));
    for (int k = 0; k <= kb; ++k) {
      const double a = kb ? (kPi / 2) * k / kb : kPi / 2;
      rings.push_back(
          rounded_rect(ax, az, rho0 + rb * std::sin(a), -hy + rb * (1 - std::cos(a)), q));
    }
  } else {
    for (double s : {1.0 / 3.0, 2.0 / 3.0}) rings.push_back(rounded_rect(ax, az, rc, -hy, q, s));
    rings.push_back(rounded_rect(ax, az, rc, -hy, q));
  }
  // Sides.
  const double y0 = bevel_bottom ? -hy + rb : -hy, y1 = hy - rb;
  for (int m = 1; m < hs; ++m)
    rings.push_back(rounded_rect(ax, az, rc, y0 + (y1 - y0) * m / hs, q));
  // Top bevel and cap.
  for (int k = kb; k >= 0; --k) {
    const double a = kb ? (kPi / 2) * k / kb : kPi / 2;
    rings.push_back(rounded_rect(ax, az, rho0 + rb * std::sin(a), hy - rb * (1 - std::cos(a)), q));
  }
  for (double s : {2.0 / 3.0, 1.0 / 3.0}) rings.push_back(rounded_rect(ax, az, rho0, hy, q, s));
  return loft(rings);
}

Mesh superellipsoid(const Vector3d& radii, double e_lat, double e_lon, int segments) {
  if (segments < 3) throw PreconditionError("superellipsoid: need at least 3 segments");
  const int nl = std::max(3, segments / 2);
  std::vector<Ring> rings;
  rings.push_back({Vector3d(0, -radii.y(), 0)});
  for (int k = 1; k < nl; ++k) {
    const double eta = -kPi / 2 + kPi * k / nl;
    const double ce = spow(std::cos(eta), e_lat), se = spow(std::sin(eta), e_lat);
    Ring ring(segments);
    for (int j = 0; j < segments; ++j) {
      const double w = 2 * kPi * j / segments;
      ring[j] = Vector3d(radii.x() * ce * spow(std::cos(w), e_lon), radii.y() * se,
                         radii.z() * ce * spow(std::sin(w), e_lon));
    }
    rings.push_back(std::move(ring));
  }
  rings.push_back({Vector3d(0, radii.y(), 0)});
  return loft(rings);
}

Mesh ellipsoid(const Vector3d& radii, int segments) {
  return superellipsoid(radii, 1, 1, segments);
}

std::vector<Vector3d> bezier(const Vector3d& p0, const Vector3d& p1, const Vector3d& p2,
                             const Vector3d& p3, int n) {
  std::vector<Vector3d> pts;
  pts.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, s = 1 - t;
    pts.push_back(s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3);
  }
  return pts;
}

std::vector<Vector3d> arc(const Vector3d& center, const Vector3d& u, const Vector3d& v,
                          double radius, double a0, double a1, int n) {
  std::vector<Vector3d> pts;
  pts.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    pts.push_back(center + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return pts;
}

Mesh tube(const std::vector<Vector3d>& path, double radius, int segments) {
  const int n = static_cast<int>(path.size());
  if (n < 2) throw PreconditionError("tube: need at least two path points");
  if (segments < 3) throw PreconditionError("tube: need at least 3 segments");
  if (!(radius > 0)) throw PreconditionError("tube: non-positive radius");
  std::vector<Vector3d> tangent(n);
  for (int i = 0; i < n; ++i) {
    const Vector3d d = path[std::min(i + 1, n - 1)] - path[std::max(i - 1, 0)];
    if (d.norm() <= 0) throw PreconditionError("tube: repeated path point");
    tangent[i] = d.normalized();
  }
  // Initial normal: perpendicular to the first tangent, built from the least aligned axis.
  Vector3d axis = Vector3d::UnitX();
  if (std::abs(tangent[0].y()) < std::abs(tangent[0].dot(axis))) axis = Vector3d::UnitY();
  if (std::abs(tangent[0].z()) < std::abs(tangent[0].dot(axis))) axis = Vector3d::UnitZ();
  Vector3d normal = tangent[0].cross(axis).normalized();
  std::vector<Ring> rings;
  rings.reserve(n);
  for (int i = 0; i < n; ++i) {
    if (i > 0) {  // parallel transport: project the previous normal onto the new normal plane
      normal = (normal - normal.dot(tangent[i]) * tangent[i]).normalized();
    }
    const Vector3d binormal = tangent[i].cross(normal);
    Ring ring(segments);
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * j / segments;
      ring[j] = path[i] + radius * (std::cos(a) * normal + std::sin(a) * binormal);
    }
    rings.push_back(std::move(ring));
  }
  return loft(rings);
}

Mesh torus_arc(const Vector3d& center, const Vector3d& u, const Vector3d& v, double major,
               double minor, double a0, double a1, int segments) {
  const int n = std::max(4, static_cast<int>(std::ceil(segments * std::abs(a1 - a0) / (2 * kPi))));
  return tube(arc(center, u, v, major, a0, a1, n), minor, std::max(6, segments / 2));
}

double naca_half_thickness(double x, double t) {
  x = std::clamp(x, 0.0, 1.0);
  return 5 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

Ring airfoil_ring(const Vector3d& leading_edge, const Vector3d& chord_dir,
                  const Vector3d& thickness_dir, double chord, double thickness_ratio, int points) {
  const int m = std::max(3, points);
  auto at = [&](double x, double side) {
    const double yt = x >= 1.0 ? 0.0 : side * naca_half_thickness(x, thickness_ratio);
    return Vector3d(leading_edge + chord * (x * chord_dir + yt * thickness_dir));
  };
  auto station = [&](int i) { return 0.5 * (1 - std::cos(kPi * i / m)); };
  Ring ring;
  ring.reserve(2 * m);
  ring.push_back(at(1.0, 0));                                           // trailing edge
  for (int i = m - 1; i >= 1; --i) ring.push_back(at(station(i), +1));  // upper surface
  ring.push_back(at(0.0, 0));                                           // leading edge
  for (int i = 1; i <= m - 1; ++i) ring.push_back(at(station(i), -1));  // lower surface
  return ring;
}

Mesh concatenate(const std::vector<Mesh>& meshes) {
  int nv = 0, nf = 0;
  for (const auto& m : meshes) {
    nv += m.num_vertices();
    nf += m.num_faces();
  }
  Mesh out;
  out.V.resize(nv, 3);
  out.F.resize(nf, 3);
  int v = 0, f = 0;
  for (const auto& m : meshes) {
    out.V.middleRows(v, m.num_vertices()) = m.V;
    out.F.middleRows(f, m.num_faces()) = m.F.array() + v;
    v += m.num_vertices();
    f += m.num_faces();
  }
  return out;
}

}  // namespace partsynth::sample
