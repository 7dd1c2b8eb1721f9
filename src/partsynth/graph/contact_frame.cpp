// Tested by tests/graph/build_shape_graph_test.cpp (contact centers and normals).
#include "partsynth/graph/contact_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "partsynth/core/error.h"
#include "partsynth/geometry/pca.h"

namespace partsynth {
namespace {

/// A unit vector orthogonal to v (v unit).
Eigen::Vector3d any_orthogonal(const Eigen::Vector3d& v) {
  Eigen::Index least;
  v.cwiseAbs().minCoeff(&least);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[least] = 1.0;
  return v.cross(e).normalized();
}

}  // namespace

Contact contact_from_points(const std::vector<Eigen::Vector3d>& points,
                            const Eigen::Vector3d& p_minus_q) {
  if (points.empty()) throw PreconditionError("contact_from_points: no contact points");
  Contact c;
  c.num_points = static_cast<int>(points.size());
  Eigen::MatrixXd P(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = points[i];
  const Pca3 pca = pca3(P);
  c.center = pca.mean;
  c.eigenvalues = pca.eigenvalues;
  Eigen::Vector3d hint = p_minus_q.array().isFinite().all() && p_minus_q.norm() > 0
                             ? p_minus_q.normalized()
                             : Eigen::Vector3d::UnitY();
  const double l0 = pca.eigenvalues[0], l1 = pca.eigenvalues[1];
  Eigen::Vector3d v0, v1, n;
  if (l0 <= 0.0) {
    // One distinct point: normal along the centers, the rest arbitrary.
    c.degenerate = true;
    n = hint;
    v0 = any_orthogonal(n);
  } else if (l1 <= 1e-6 * l0) {
    // Collinear points: the line is the first vector; the normal is the center direction made
    // orthogonal to it.
    c.degenerate = true;
    v0 = pca.axes.col(0);
    n = hint - hint.dot(v0) * v0;
    n = n.norm() > 1e-9 ? n.normalized() : any_orthogonal(v0);
  } else {
    v0 = pca.axes.col(0);
    n = pca.axes.col(2);
  }
  if (n.dot(hint) < 0) n = -n;
  v1 = n.cross(v0).normalized();  // right-handed (v0, v1, n)
  v0 = v1.cross(n).normalized();
  c.vectors.col(0) = v0;
  c.vectors.col(1) = v1;
  c.vectors.col(2) = n;
  // Range of the points in the plane of the first two vectors.
  Eigen::MatrixXd local = (P.rowwise() - c.center.transpose()) * c.vectors.leftCols<2>();
  const Eigen::Vector2d range = local.colwise().maxCoeff() - local.colwise().minCoeff();
  c.diameter = range.norm();
  return c;
}

}  // namespace partsynth
