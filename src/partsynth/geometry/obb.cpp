#include "partsynth/geometry/obb.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "partsynth/core/error.h"
#include "partsynth/core/mesh_shape.h"

namespace partsynth {
namespace {

void check_dir(const Eigen::Vector3d& dir, const char* where) {
  if (!dir.array().isFinite().all() || dir.squaredNorm() == 0.0)
    throw PreconditionError(std::string(where) + ": direction must be non-zero and finite");
}

void check_ids(const Eigen::MatrixXd& V, const std::vector<int>& ids, const char* where) {
  require_vertices_shape(where, V);
  if (ids.empty()) throw PreconditionError(std::string(where) + ": empty vertex list");
  for (int v : ids)
    if (v < 0 || v >= V.rows())
      throw PreconditionError(std::string(where) + ": vertex index " + std::to_string(v) +
                              " out of range [0, " + std::to_string(V.rows()) + ")");
}

/// Center and half extents of the points in the frame `axes` (no validation).
void fit_extents(const Eigen::MatrixXd& V, const std::vector<int>* ids, const Eigen::Matrix3d& axes,
                 Obb& box) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const Eigen::Matrix3d at = axes.transpose();
  auto add = [&](Eigen::Index r) {
    const Eigen::Vector3d q = at * V.row(r).transpose();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  if (ids) {
    for (int r : *ids) add(r);
  } else {
    for (Eigen::Index r = 0; r < V.rows(); ++r) add(r);
  }
  box.axes = axes;
  box.center = axes * (0.5 * (lo + hi));
  box.half_extents = 0.5 * (hi - lo);
}

/// 2D convex hull (Andrew's monotone chain), counter-clockwise, no collinear points.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

/// Turn axes i and j (tied) of `axes` to the minimum-area rectangle of the points projected onto
/// their plane; updates axes and variances (covariance C given). Returns false if not applicable.
bool refine_pair(const Eigen::MatrixXd& V, const std::vector<int>* ids, const Eigen::Matrix3d& C,
                 int i, int j, Eigen::Matrix3d& axes, Eigen::Vector3d& variances) {
  const Eigen::Vector3d ai = axes.col(i), aj = axes.col(j);
  std::vector<Eigen::Vector2d> pts;
  auto add = [&](Eigen::Index r) {
    const Eigen::Vector3d p = V.row(r).transpose();
    pts.emplace_back(ai.dot(p), aj.dot(p));
  };
  if (ids) {
    pts.reserve(ids->size());
    for (int r : *ids) add(r);
  } else {
    pts.reserve(static_cast<size_t>(V.rows()));
    for (Eigen::Index r = 0; r < V.rows(); ++r) add(r);
  }
  const std::vector<Eigen::Vector2d> hull = convex_hull_2d(std::move(pts));
  if (hull.size() < 3) return false;
  double best_area = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_u(1.0, 0.0);
  for (size_t e = 0; e < hull.size(); ++e) {
    Eigen::Vector2d u = hull[(e + 1) % hull.size()] - hull[e];
    const double len = u.norm();
    if (len == 0.0) continue;
    u /= len;
    const Eigen::Vector2d w(-u.y(), u.x());
    double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_w = lo_u, hi_w = -lo_u;
    for (const Eigen::Vector2d& q : hull) {
      lo_u = std::min(lo_u, u.dot(q));
      hi_u = std::max(hi_u, u.dot(q));
      lo_w = std::min(lo_w, w.dot(q));
      hi_w = std::max(hi_w, w.dot(q));
    }
    const double area = (hi_u - lo_u) * (hi_w - lo_w);
    if (area < best_area * (1.0 - 1e-12)) {
      best_area = area;
      best_u = u;
    }
  }
  Eigen::Vector3d ni = best_u.x() * ai + best_u.y() * aj;
  Eigen::Vector3d nj = -best_u.y() * ai + best_u.x() * aj;
  double vi = ni.dot(C * ni), vj = nj.dot(C * nj);
  if (vj > vi) {
    std::swap(ni, nj);
    std::swap(vi, vj);
  }
  axes.col(i) = ni;
  axes.col(j) = nj;
  variances[i] = std::max(vi, 0.0);
  variances[j] = std::max(vj, 0.0);
  Eigen::Vector3d a0 = axes.col(0), a1 = axes.col(1);
  canonical_axis_sign(a0);
  canonical_axis_sign(a1);
  axes.col(0) = a0;
  axes.col(1) = a1;
  axes.col(2) = a0.cross(a1);
  return true;
}

Obb obb_from_pca(const Eigen::MatrixXd& V, const std::vector<int>* ids, const Pca3& pca,
                 const ObbOptions& options) {
  Eigen::Matrix3d axes = pca.axes;
  Eigen::Vector3d variances = pca.eigenvalues;
  if (options.refine_tied_axes) {
    const bool t01 = eigenvalues_tied(variances, 0, 1, options.tie_rel_tol);
    const bool t12 = eigenvalues_tied(variances, 1, 2, options.tie_rel_tol);
    const Eigen::Matrix3d C = pca.axes * variances.asDiagonal() * pca.axes.transpose();
    if (t01 && !t12) refine_pair(V, ids, C, 0, 1, axes, variances);
    if (t12 && !t01) refine_pair(V, ids, C, 1, 2, axes, variances);
  }
  Obb box;
  fit_extents(V, ids, axes, box);
  box.variances = variances;
  return box;
}

}  // namespace

double Obb::diameter() const { return 2.0 * half_extents.norm(); }

double Obb::volume() const { return 8.0 * half_extents.prod(); }

bool Obb::contains(const Eigen::Vector3d& p, double tol) const {
  const Eigen::Vector3d l = to_local(p);
  return (l.cwiseAbs() - half_extents).maxCoeff() <= tol;
}

std::array<Eigen::Vector3d, 8> Obb::corners() const {
  std::array<Eigen::Vector3d, 8> out;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d l;
    for (int i = 0; i < 3; ++i) l[i] = ((k >> i) & 1) ? half_extents[i] : -half_extents[i];
    out[static_cast<size_t>(k)] = to_world(l);
  }
  return out;
}

Eigen::Vector3d Obb::to_local(const Eigen::Vector3d& p) const {
  return axes.transpose() * (p - center);
}

Eigen::Vector3d Obb::to_world(const Eigen::Vector3d& local) const { return center + axes * local; }

int Obb::longest_axis() const {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (half_extents[i] > half_extents[k]) k = i;
  return k;
}

int Obb::best_aligned_axis(const Eigen::Vector3d& dir) const {
  check_dir(dir, "Obb::best_aligned_axis");
  const Eigen::Vector3d c = (axes.transpose() * dir).cwiseAbs();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (c[i] > c[k]) k = i;
  return k;
}

bool Obb::axes_ambiguous(int i, int j, double rel_tol) const {
  return eigenvalues_tied(variances, i, j, rel_tol);
}

Eigen::Vector3d Obb::best_aligned_direction(const Eigen::Vector3d& dir, double rel_tol) const {
  check_dir(dir, "Obb::best_aligned_direction");
  const int k = best_aligned_axis(dir);
  Eigen::Vector3d proj = Eigen::Vector3d::Zero();
  int tied = 0;
  for (int j = 0; j < 3; ++j) {
    if (j == k || eigenvalues_tied(variances, k, j, rel_tol)) {
      proj += axes.col(j).dot(dir) * axes.col(j);
      ++tied;
    }
  }
  if (tied == 1) {
    Eigen::Vector3d a = axes.col(k);
    return a.dot(dir) < 0 ? Eigen::Vector3d(-a) : a;
  }
  return proj.normalized();  // |proj| >= |dir|/sqrt(3) > 0 since the best axis is in the span
}

Obb obb_from_points(const Eigen::MatrixXd& points, const ObbOptions& options) {
  const Pca3 pca = pca3(points);  // validates
  return obb_from_pca(points, nullptr, pca, options);
}

Obb obb_from_points(const Eigen::MatrixXd& V, const std::vector<int>& vertex_ids,
                    const ObbOptions& options) {
  check_ids(V, vertex_ids, "obb_from_points");
  const Pca3 pca = pca3(V, vertex_ids);
  return obb_from_pca(V, &vertex_ids, pca, options);
}

Obb obb_from_faces(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                   const std::vector<int>& face_ids, const ObbOptions& options) {
  require_faces_shape("obb_from_faces", F);
  if (face_ids.empty()) throw PreconditionError("obb_from_faces: empty face list");
  std::vector<int> verts;
  verts.reserve(face_ids.size() * 3);
  for (int f : face_ids) {
    if (f < 0 || f >= F.rows())
      throw PreconditionError("obb_from_faces: face index " + std::to_string(f) +
                              " out of range [0, " + std::to_string(F.rows()) + ")");
    for (int k = 0; k < 3; ++k) verts.push_back(F(f, k));
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return obb_from_points(V, verts, options);
}

Obb obb_in_frame(const Eigen::MatrixXd& V, const std::vector<int>& vertex_ids,
                 const Eigen::Matrix3d& axes) {
  check_ids(V, vertex_ids, "obb_in_frame");
  Obb box;
  fit_extents(V, &vertex_ids, axes, box);
  if (!box.center.array().isFinite().all() || !box.half_extents.array().isFinite().all())
    throw PreconditionError("obb_in_frame: points are not finite");
  return box;
}

}  // namespace partsynth
