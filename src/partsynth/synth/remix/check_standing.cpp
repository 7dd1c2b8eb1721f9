// Tested by tests/synth/remix_checks_test.cpp (each remix check on built shapes).
#include "partsynth/synth/remix/check_standing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

using P2 = Eigen::Vector2d;

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<P2> convex_hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end(), [](const P2& a, const P2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double segment_distance(const P2& p, const P2& a, const P2& b) {
  const P2 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

Standing standing(const Mesh& mesh, const Eigen::Vector3d& up_in, double ground_tolerance) {
  Standing s;
  if (mesh.num_faces() == 0) return s;
  const Eigen::Vector3d up = up_in.normalized();
  Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  const Eigen::VectorXd area = face_areas(mesh.V, mesh.F);
  double total = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<char> used(static_cast<size_t>(mesh.num_vertices()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      c += mesh.V.row(mesh.F(f, k)).transpose();
      used[static_cast<size_t>(mesh.F(f, k))] = 1;
    }
    com += area[f] * c / 3.0;
    total += area[f];
  }
  s.center_of_mass = total > 0 ? Eigen::Vector3d(com / total) : com;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double low = std::numeric_limits<double>::infinity();
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    const Eigen::Vector3d x = mesh.V.row(v).transpose();
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    low = std::min(low, x.dot(up));
  }
  const double diag = std::max((hi - lo).norm(), 1e-300);
  std::vector<P2> ground;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    const Eigen::Vector3d x = mesh.V.row(v).transpose();
    if (x.dot(up) <= low + ground_tolerance * diag) ground.emplace_back(x.dot(e1), x.dot(e2));
  }
  s.ground_vertices = static_cast<int>(ground.size());
  const std::vector<P2> hull = convex_hull(std::move(ground));
  s.hull_vertices = static_cast<int>(hull.size());
  const P2 c(s.center_of_mass.dot(e1), s.center_of_mass.dot(e2));
  double boundary = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (size_t i = 0; i < hull.size(); ++i) {
    const P2& a = hull[i];
    const P2& b = hull[(i + 1) % hull.size()];
    boundary = std::min(boundary, hull.size() == 1 ? (c - a).norm() : segment_distance(c, a, b));
    if (hull.size() >= 3 && cross(a, b, c) < 0) inside = false;
  }
  s.margin = (inside ? boundary : -boundary) / diag;
  return s;
}

CheckResult check_standing(const Mesh& mesh, const Eigen::Vector3d& up, double ground_tolerance,
                           double min_margin, bool applies) {
  CheckResult c = start_check("standing", min_margin, false);
  c.applies = applies;
  const Standing s = standing(mesh, up, ground_tolerance);
  c.value = s.margin;
  c.detail = {
      {"center_of_mass", {s.center_of_mass.x(), s.center_of_mass.y(), s.center_of_mass.z()}},
      {"ground_vertices", s.ground_vertices},
      {"hull_vertices", s.hull_vertices},
      {"density", "surface"}};
  decide(c);
  return c;
}

}  // namespace partsynth
