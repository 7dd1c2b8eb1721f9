#include "partsynth/graph/find_symmetry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>

#include <Eigen/Geometry>

#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {
namespace {

using Transform = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

/// The distinct vertices of a part, as rows.
Eigen::MatrixXd part_vertices(const Mesh& mesh, const PartNode& part) {
  std::vector<int> ids;
  ids.reserve(part.faces.size() * 3);
  for (int f : part.faces)
    for (int k = 0; k < 3; ++k) ids.push_back(mesh.F(f, k));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  Eigen::MatrixXd P(ids.size(), 3);
  for (size_t i = 0; i < ids.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = mesh.V.row(ids[i]);
  return P;
}

/// Up to n rows of P spread evenly.
Eigen::MatrixXd sample_rows(const Eigen::MatrixXd& P, int n) {
  if (P.rows() <= n) return P;
  Eigen::MatrixXd S(n, 3);
  for (int i = 0; i < n; ++i) S.row(i) = P.row(static_cast<Eigen::Index>((i * P.rows()) / n));
  return S;
}

/// The sorted half extents of a and b agree within tol × the larger part's largest half extent.
/// Relative to the part's size, not to each axis: two legs 4 and 5.5 units thick and 34 long
/// differ by 25 % in thickness but by 4 % of their size, and the geometric test decides.
bool extents_similar(const Obb& a, const Obb& b, double tol) {
  Eigen::Vector3d ea = a.half_extents, eb = b.half_extents;
  std::sort(ea.data(), ea.data() + 3);
  std::sort(eb.data(), eb.data() + 3);
  const double size = std::max(ea[2], eb[2]);
  if (size <= 0) return true;
  return (ea - eb).cwiseAbs().maxCoeff() <= tol * size;
}

/// Mean distance from transformed samples to the nearest vertex of b.
double transfer_error(const Eigen::MatrixXd& samples, const Transform& T,
                      const PointKdTree& tree_b) {
  double sum = 0;
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    double d2 = 0;
    tree_b.nearest(T(samples.row(i).transpose()), &d2);
    sum += std::sqrt(d2);
  }
  return sum / double(std::max<Eigen::Index>(samples.rows(), 1));
}

}  // namespace

std::vector<SymmetryEdge> find_symmetry(const Mesh& mesh, const std::vector<PartNode>& parts,
                                        double shape_diagonal, const GraphOptions& options) {
  std::vector<SymmetryEdge> out;
  const int np = static_cast<int>(parts.size());
  if (!options.detect_symmetry || np < 2 || shape_diagonal <= 0) return out;
  const double tol = options.symmetry_tolerance * shape_diagonal;
  // Symmetries keep up (GraphOptions::up): a mirror's normal lies within the tolerance of the
  // horizontal plane, a rotation axis within it of up.
  const Eigen::Vector3d up = options.up.normalized();
  const double lean = std::sin(options.symmetry_up_tolerance_degrees * std::numbers::pi / 180.0);

  std::vector<Eigen::MatrixXd> verts(np), samples(np);
  std::vector<std::unique_ptr<PointKdTree>> trees(np);
  auto prepare = [&](int i) {
    if (trees[i]) return;
    verts[i] = part_vertices(mesh, parts[i]);
    samples[i] = sample_rows(verts[i], options.symmetry_samples);
    trees[i] = std::make_unique<PointKdTree>(verts[i]);
  };

  for (int a = 0; a < np; ++a)
    for (int b = a + 1; b < np; ++b) {
      const PartNode &pa = parts[a], &pb = parts[b];
      if (pa.label != pb.label) continue;
      if (!extents_similar(pa.obb, pb.obb, options.symmetry_extent_tolerance)) continue;
      const Eigen::Vector3d ca = pa.obb.center, cb = pb.obb.center;
      const Eigen::Vector3d t = cb - ca;
      if (t.norm() < 1e-12 * shape_diagonal) continue;  // coincident parts: not a symmetry
      prepare(a);
      prepare(b);
      std::optional<SymmetryEdge> best;
      // T maps a onto b, T_inv b onto a; the error is the larger of the two directions, so a
      // part that merely fits inside a larger one (small a→b error) is not symmetric to it.
      auto consider = [&](SymmetryKind kind, const Transform& T, const Transform& T_inv) {
        if ((T(ca) - cb).norm() > tol) return;
        const double err = std::max(transfer_error(samples[a], T, *trees[b]),
                                    transfer_error(samples[b], T_inv, *trees[a]));
        if (err <= tol && (!best || err < best->error * shape_diagonal - 1e-15))
          best = SymmetryEdge{a, b, kind, err / shape_diagonal};
      };
      consider(
          SymmetryKind::translational,
          [t](const Eigen::Vector3d& x) { return Eigen::Vector3d(x + t); },
          [t](const Eigen::Vector3d& x) { return Eigen::Vector3d(x - t); });
      const Eigen::Vector3d n = t.normalized(), mid = 0.5 * (ca + cb);
      const Transform mirror = [n, mid](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(x - 2.0 * (x - mid).dot(n) * n);
      };
      if (std::abs(n.dot(up)) <= lean) consider(SymmetryKind::reflective, mirror, mirror);
      // Rotations: a third same-label part fixes the circle through the three centers.
      for (int c = 0; c < np; ++c) {
        if (c == a || c == b || parts[c].label != pa.label) continue;
        const Eigen::Vector3d cc = parts[c].obb.center;
        const Eigen::Vector3d u = cb - ca, v = cc - ca, w = u.cross(v);
        const double w2 = w.squaredNorm();
        if (w2 < 1e-12 * std::pow(shape_diagonal, 4)) continue;  // collinear centers
        const Eigen::Vector3d o =
            ca + (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
        const Eigen::Vector3d axis = w.normalized();
        if (axis.cross(up).norm() > lean) continue;  // the axis leans away from up
        const Eigen::Vector3d ra = ca - o, rb = cb - o;
        const double angle = std::atan2(axis.dot(ra.cross(rb)), ra.dot(rb));
        const Eigen::AngleAxisd R(angle, axis), R_inv(-angle, axis);
        consider(
            SymmetryKind::rotational,
            [R, o](const Eigen::Vector3d& x) { return Eigen::Vector3d(o + R * (x - o)); },
            [R_inv, o](const Eigen::Vector3d& x) { return Eigen::Vector3d(o + R_inv * (x - o)); });
      }
      if (best) out.push_back(*best);
    }
  return out;
}

}  // namespace partsynth
