// Tested by tests/datasets/shapenet_import_test.cpp (labels moved from points to faces).
#include "partsynth/io/point_label_transfer.h"

#include <array>
#include <vector>

#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {

LabelTransfer transfer_point_labels(const Mesh& mesh, const Eigen::MatrixXd& points,
                                    const Eigen::VectorXi& point_labels, double far_distance) {
  const int nf = mesh.num_faces();
  LabelTransfer out;
  out.labels = Eigen::VectorXi::Constant(nf, -1);
  std::vector<int> keep;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    if (point_labels[i] >= 0) keep.push_back(static_cast<int>(i));
  if (keep.empty()) return out;
  Eigen::MatrixXd P(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i)
    P.row(static_cast<Eigen::Index>(i)) = points.row(keep[i]);
  const PointKdTree tree(std::move(P));
  const double far2 = far_distance * far_distance;
  constexpr double a = 2.0 / 3.0, b = 1.0 / 6.0;
  const std::array<std::array<double, 3>, 4> bary = {
      {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {a, b, b}, {b, a, b}, {b, b, a}}};
  for (int f = 0; f < nf; ++f) {
    const Eigen::RowVector3d p0 = mesh.V.row(mesh.F(f, 0)), p1 = mesh.V.row(mesh.F(f, 1)),
                             p2 = mesh.V.row(mesh.F(f, 2));
    std::array<int, 4> vote{};
    for (size_t s = 0; s < bary.size(); ++s) {
      const Eigen::Vector3d q = (bary[s][0] * p0 + bary[s][1] * p1 + bary[s][2] * p2).transpose();
      double d2 = 0;
      const int nearest = tree.nearest(q, &d2);
      vote[s] = point_labels[keep[static_cast<size_t>(nearest)]];
      if (s == 0 && d2 > far2) ++out.far;
    }
    int best = vote[0], best_count = 0;
    bool unanimous = true;
    for (int v : vote) {
      unanimous = unanimous && v == vote[0];
      int count = 0;
      for (int w : vote) count += w == v;
      if (count > best_count) {  // the first label reaching a count wins: the centroid's on a tie
        best = v;
        best_count = count;
      }
    }
    out.labels[f] = best;
    if (!unanimous) ++out.ambiguous;
  }
  return out;
}

Eigen::MatrixXd align_to_bounding_box(const Eigen::MatrixXd& points, const Mesh& mesh) {
  if (points.rows() == 0 || mesh.num_vertices() == 0) return points;
  const Eigen::RowVector3d plo = points.colwise().minCoeff(), phi = points.colwise().maxCoeff();
  const Eigen::RowVector3d mlo = mesh.V.colwise().minCoeff(), mhi = mesh.V.colwise().maxCoeff();
  Eigen::MatrixXd out(points.rows(), 3);
  for (int k = 0; k < 3; ++k) {
    const double extent = phi[k] - plo[k];
    const double scale = extent > 0 ? (mhi[k] - mlo[k]) / extent : 1.0;
    out.col(k) = ((points.col(k).array() - plo[k]) * scale + mlo[k]).matrix();
  }
  return out;
}

}  // namespace partsynth
