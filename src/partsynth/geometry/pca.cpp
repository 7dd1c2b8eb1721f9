#include "partsynth/geometry/pca.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "partsynth/core/error.h"

namespace partsynth {

void canonical_axis_sign(Eigen::Vector3d& v) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[k])) k = i;
  if (v[k] < 0) v = -v;
}

namespace {

/// A unit vector orthogonal to unit vector a: a × (coordinate axis least aligned with a).
Eigen::Vector3d canonical_orthogonal(const Eigen::Vector3d& a) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(a[i]) < std::abs(a[k])) k = i;
  return a.cross(Eigen::Vector3d::Unit(k)).normalized();
}

void check_points(const Eigen::MatrixXd& points, const char* where) {
  if (points.cols() != 3)
    throw PreconditionError(std::string(where) + ": points must be #N by 3, got " +
                            std::to_string(points.cols()) + " columns");
}

/// Conventions of Pca3 applied to an eigen-decomposition (ascending, as Eigen returns it).
Pca3 from_eigen(const Eigen::Vector3d& mean,
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& es) {
  Pca3 out;
  out.mean = mean;
  const double mean_scale = mean.cwiseAbs().maxCoeff();
  Eigen::Vector3d lam(es.eigenvalues()[2], es.eigenvalues()[1], es.eigenvalues()[0]);
  lam = lam.cwiseMax(0.0);
  const double l0 = lam[0];
  const double single = 1e-13 * mean_scale;
  if (l0 <= single * single) {  // one point (or copies of it)
    return out;                 // identity axes, zero eigenvalues
  }
  const double noise = 1e-12 * l0 + 1e-13 * mean_scale * std::sqrt(l0);
  for (int k = 1; k < 3; ++k)
    if (lam[k] <= noise) lam[k] = 0.0;
  Eigen::Vector3d a0 = es.eigenvectors().col(2).normalized();
  Eigen::Vector3d a1;
  if (lam[1] == 0.0) {  // collinear: the perpendicular plane has no preferred direction
    a1 = canonical_orthogonal(a0);
  } else {
    a1 = es.eigenvectors().col(1);
    a1 -= a0.dot(a1) * a0;
    const double len = a1.norm();
    a1 = len > 1e-6 ? Eigen::Vector3d(a1 / len) : canonical_orthogonal(a0);
  }
  canonical_axis_sign(a0);
  canonical_axis_sign(a1);
  out.axes.col(0) = a0;
  out.axes.col(1) = a1;
  out.axes.col(2) = a0.cross(a1);
  out.eigenvalues = lam;
  return out;
}

void check_moments(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
  if (!mean.array().isFinite().all() || !covariance.array().isFinite().all())
    throw PreconditionError("pca3: points are not finite");
}

}  // namespace

Pca3 pca3_from_covariance(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
  check_moments(mean, covariance);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.compute(covariance);
  return from_eigen(mean, es);
}

Pca3 pca3_from_covariance_direct(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
  check_moments(mean, covariance);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(covariance);
  if (!es.eigenvalues().array().isFinite().all() || !es.eigenvectors().array().isFinite().all())
    es.compute(covariance);
  return from_eigen(mean, es);
}

Pca3 pca3(const Eigen::MatrixXd& points) {
  check_points(points, "pca3");
  const Eigen::Index n = points.rows();
  if (n == 0) throw PreconditionError("pca3: empty point set");
  const Eigen::Vector3d mean = points.colwise().mean().transpose();
  const Eigen::MatrixXd d = points.rowwise() - mean.transpose();
  const Eigen::Matrix3d cov = (d.transpose() * d) / static_cast<double>(n);
  return pca3_from_covariance(mean, cov);
}

Pca3 pca3(const Eigen::MatrixXd& points, const std::vector<int>& rows) {
  check_points(points, "pca3");
  if (rows.empty()) throw PreconditionError("pca3: empty index list");
  const Eigen::Index nv = points.rows();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int r : rows) {
    if (r < 0 || r >= nv)
      throw PreconditionError("pca3: row index " + std::to_string(r) + " out of range [0, " +
                              std::to_string(nv) + ")");
    sum += points.row(r).transpose();
  }
  const double n = static_cast<double>(rows.size());
  const Eigen::Vector3d mean = sum / n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int r : rows) {
    const Eigen::Vector3d d = points.row(r).transpose() - mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= n;
  return pca3_from_covariance(mean, cov);
}

bool eigenvalues_tied(const Eigen::Vector3d& eigenvalues, int i, int j, double rel_tol) {
  if (i < 0 || i > 2 || j < 0 || j > 2)
    throw PreconditionError("axes_ambiguous: axis index out of range [0, 3)");
  if (!(rel_tol >= 0.0)) throw PreconditionError("axes_ambiguous: rel_tol must be >= 0");
  const double li = eigenvalues[i], lj = eigenvalues[j];
  return std::abs(li - lj) <= rel_tol * std::max(li, lj);
}

bool axes_ambiguous(const Pca3& pca, int i, int j, double rel_tol) {
  return eigenvalues_tied(pca.eigenvalues, i, j, rel_tol);
}

}  // namespace partsynth
